# `cmake --install BUILD [--prefix DIR]`: the avatara command and the editor, and for programs
# that embed Avatara the libraries, their headers, a CMake package and a pkg-config file:
#   find_package(Avatara) → Avatara::runtime, Avatara::espeak, Avatara::opencc, Avatara::assimp, Avatara::gltf
#   pkg-config --cflags --libs avatara
# The libraries are static; the package finds what they link (glm, pugixml, Eigen, espeak-ng,
# OpenCC, assimp, libzip, tinygltf, stb) again on the integrator's machine.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(avatara_exported avatara_runtime avatara_plugin_espeak avatara_plugin_opencc avatara_plugin_assimp avatara_plugin_gltf)
set_target_properties(avatara_runtime PROPERTIES EXPORT_NAME runtime)
set_target_properties(avatara_plugin_espeak PROPERTIES EXPORT_NAME espeak)
set_target_properties(avatara_plugin_opencc PROPERTIES EXPORT_NAME opencc)
set_target_properties(avatara_plugin_assimp PROPERTIES EXPORT_NAME assimp)
set_target_properties(avatara_plugin_gltf PROPERTIES EXPORT_NAME gltf)

install(TARGETS avatara avatara-editor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${avatara_exported} EXPORT AvataraTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/avatara)
foreach(folder runtime plugins/espeak plugins/opencc plugins/assimp plugins/gltf)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/${folder}/" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/avatara/${folder}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES "${PROJECT_BINARY_DIR}/runtime/core/build_config.h" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/avatara/runtime/core)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/samples/" DESTINATION ${CMAKE_INSTALL_DATADIR}/avatara/samples)

install(EXPORT AvataraTargets NAMESPACE Avatara:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Avatara)
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/AvataraConfig.cmake.in" "${PROJECT_BINARY_DIR}/AvataraConfig.cmake"
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Avatara)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/AvataraConfigVersion.cmake" COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/AvataraConfig.cmake" "${PROJECT_BINARY_DIR}/AvataraConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Avatara)
# The .pc file finds the prefix from where it lies: up from LIBDIR/pkgconfig.
file(RELATIVE_PATH avatara_pc_up "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
configure_file("${PROJECT_SOURCE_DIR}/cmake/avatara.pc.in" "${PROJECT_BINARY_DIR}/avatara.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/avatara.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
