# QtTest suites, one per module, registered with ctest. Suites that need OpenGL run under
# `xvfb-run -a` (Mesa's llvmpipe), so plain `ctest` works without a display. Suites that run in
# a few seconds carry the label `quick`: `ctest -L quick` while working, everything before a commit.
find_package(Qt6 REQUIRED COMPONENTS Test)
find_program(XVFB_RUN xvfb-run)

function(avatara_add_test name)
  cmake_parse_arguments(ARG "GL;QUICK" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE Qt6::Test ${ARG_LIBS})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_compile_definitions(${name} PRIVATE
    AVATARA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AVATARA_BINARY="$<TARGET_FILE:avatara>")
  avatara_configure_target(${name})
  if(AVATARA_SANITIZE)
    target_compile_definitions(${name} PRIVATE AVATARA_SANITIZED=1)
  endif()
  if(ARG_GL)
    if(NOT XVFB_RUN)
      message(FATAL_ERROR "xvfb-run is needed for the OpenGL tests (scripts/setup.sh installs xvfb)")
    endif()
    add_test(NAME ${name} COMMAND ${XVFB_RUN} -a $<TARGET_FILE:${name}>)
    # One Xvfb at a time: xvfb-run -a picks a free display, but two starting at once can race.
    set_tests_properties(${name} PROPERTIES LABELS gl ENVIRONMENT "QT_QPA_PLATFORM=xcb" RESOURCE_LOCK xvfb)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  if(ARG_QUICK)
    get_test_property(${name} LABELS labels)
    if(labels)
      set_tests_properties(${name} PROPERTIES LABELS "${labels};quick")
    else()
      set_tests_properties(${name} PROPERTIES LABELS quick)
    endif()
  endif()
endfunction()

avatara_add_test(test_weld QUICK SOURCES test_weld.cpp LIBS avatara_runtime)
avatara_add_test(test_region QUICK SOURCES test_region.cpp LIBS avatara_runtime)
avatara_add_test(test_data_path QUICK SOURCES test_data_path.cpp LIBS avatara_runtime)
avatara_add_test(test_import QUICK SOURCES test_import.cpp LIBS avatara_plugin_assimp)
avatara_add_test(test_avatar_description QUICK SOURCES test_avatar_description.cpp LIBS avatara_plugin_assimp)
avatara_add_test(test_sample_avatar QUICK SOURCES test_sample_avatar.cpp LIBS avatara_plugin_assimp)
avatara_add_test(test_render GL QUICK SOURCES test_render.cpp LIBS Qt6::Gui avatara_render avatara_plugin_assimp)
avatara_add_test(test_cli GL SOURCES test_cli.cpp LIBS Qt6::Gui avatara_plugin_assimp)
add_dependencies(test_cli avatara)
avatara_add_test(test_face QUICK SOURCES test_face.cpp LIBS avatara_plugin_assimp avatara_plugin_openmesh)
avatara_add_test(test_levels_of_detail QUICK SOURCES test_levels_of_detail.cpp LIBS avatara_plugin_assimp avatara_plugin_openmesh)
# assimp's own BVH importer is the independent reference the parser is checked against.
avatara_add_test(test_skeleton_mapping QUICK SOURCES test_skeleton_mapping.cpp LIBS avatara_plugin_assimp)
avatara_add_test(test_bvh QUICK SOURCES test_bvh.cpp LIBS avatara_plugin_assimp assimp::assimp)
avatara_add_test(test_body QUICK SOURCES test_body.cpp LIBS avatara_plugin_assimp)
avatara_add_test(test_speech SOURCES test_speech.cpp LIBS avatara_plugin_assimp avatara_plugin_espeak avatara_plugin_opencc)
avatara_add_test(test_mandarin QUICK SOURCES test_mandarin.cpp LIBS avatara_plugin_assimp avatara_plugin_opencc)
avatara_add_test(test_behaviour_rules QUICK SOURCES test_behaviour_rules.cpp LIBS avatara_plugin_assimp avatara_plugin_opencc)
avatara_add_test(test_pipeline SOURCES test_pipeline.cpp LIBS avatara_plugin_assimp avatara_plugin_espeak avatara_plugin_opencc)
avatara_add_test(test_recorded_speech GL SOURCES test_recorded_speech.cpp LIBS avatara_plugin_espeak avatara_plugin_ffmpeg avatara_plugin_pocketsphinx avatara_viseme_corpora)
add_dependencies(test_recorded_speech avatara)
avatara_add_test(test_bml SOURCES test_bml.cpp LIBS avatara_plugin_assimp avatara_plugin_espeak avatara_plugin_opencc avatara_motiondb)
add_dependencies(test_bml avatara)
find_package(SQLite3 REQUIRED)
avatara_add_test(test_motiondb SOURCES test_motiondb.cpp cli_support.h fixtures/motion_database.h LIBS avatara_motiondb avatara_plugin_assimp SQLite::SQLite3)
add_dependencies(test_motiondb avatara)
avatara_add_test(test_annotation_exchange SOURCES test_annotation_exchange.cpp cli_support.h fixtures/motion_database.h
                 LIBS avatara_motiondb avatara_plugin_assimp)
add_dependencies(test_annotation_exchange avatara)
avatara_add_test(test_authoring QUICK SOURCES test_authoring.cpp LIBS avatara_plugin_assimp)
avatara_add_test(test_core QUICK SOURCES test_core.cpp LIBS avatara_runtime)
avatara_add_test(test_schedule QUICK SOURCES test_schedule.cpp LIBS avatara_runtime)
avatara_add_test(test_motion QUICK SOURCES test_motion.cpp fixtures/keyed_unit_library.h fixtures/sample_files.h LIBS avatara_runtime)
avatara_add_test(test_player QUICK SOURCES test_player.cpp fixtures/keyed_unit_library.h LIBS avatara_plugin_assimp)
# The central path with only the libraries linked: no `avatara` command involved.
avatara_add_test(test_performance GL SOURCES test_performance.cpp media_support.h
                 LIBS Qt6::Gui avatara_motiondb avatara_render avatara_plugin_assimp avatara_plugin_espeak avatara_plugin_opencc avatara_plugin_ffmpeg)
avatara_add_test(test_io QUICK SOURCES test_io.cpp LIBS avatara_plugin_assimp)
# tinygltf and assimp read the exported file back; the Khronos validator runs in node.
find_package(TinyGLTF REQUIRED)
avatara_add_test(test_export SOURCES test_export.cpp cli_support.h LIBS Qt6::Gui avatara_plugin_assimp assimp::assimp TinyGLTF::TinyGLTF)
add_dependencies(test_export avatara)
# The .avatara package: packed, played the same as its folder, unpacked, and refused when bad.
pkg_check_modules(TEST_XXHASH REQUIRED IMPORTED_TARGET libxxhash)
avatara_add_test(test_package SOURCES test_package.cpp cli_support.h
                 LIBS Qt6::Gui avatara_package avatara_motiondb avatara_plugin_assimp avatara_plugin_espeak PkgConfig::TEST_XXHASH)
add_dependencies(test_package avatara)
# A spoken sentence with gestures as the file's animation, evaluated as glTF defines it.
avatara_add_test(test_export_animation SOURCES test_export_animation.cpp
                 LIBS avatara_motiondb avatara_plugin_gltf avatara_plugin_assimp avatara_plugin_espeak TinyGLTF::TinyGLTF)
# three.js in Chromium against Avatara's own render (OpenGL under Xvfb).
avatara_add_test(test_export_browser GL SOURCES test_export_browser.cpp
                 LIBS Qt6::Gui avatara_render avatara_plugin_gltf avatara_plugin_assimp avatara_plugin_espeak)
# The editor, driven through its widgets with QTest events, on xcb under Xvfb: real windows,
# as a user sees them.
avatara_add_test(test_editor GL SOURCES test_editor.cpp LIBS avatara_editor avatara_motiondb avatara_package avatara_plugin_assimp)
avatara_add_test(test_editor_annotation GL SOURCES test_editor_annotation.cpp cli_support.h
                 LIBS avatara_editor avatara_motiondb avatara_plugin_assimp)
add_dependencies(test_editor_annotation avatara)

# The installed tree serves integrators: find_package(Avatara) and pkg-config both build and run
# a program outside the tree (tests/install).
add_test(NAME test_install
         COMMAND "${CMAKE_COMMAND}" -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${PROJECT_BINARY_DIR}/install-check -DSANITIZE=${AVATARA_SANITIZE}
                 -P "${PROJECT_SOURCE_DIR}/tests/install/check_install.cmake")

# The fuzz targets (fuzz/), replayed over their seeds and over every input that once crashed a
# reader (tests/corpus/<target>/), in the normal build and in seconds: a crash the fuzzer found
# stays found. Each target's function gets its own name here (AVATARA_FUZZ_ENTRY).
set(avatara_replay_sources)
foreach(target bvh face script control_protocol description motion_database eaf)
  set(wrapper "${CMAKE_CURRENT_BINARY_DIR}/fuzz_replay/${target}.cpp")
  file(CONFIGURE OUTPUT "${wrapper}" CONTENT "#define AVATARA_FUZZ_ENTRY avatara_replay_${target}\n#include \"fuzz/${target}_fuzzer.cpp\"\n")
  list(APPEND avatara_replay_sources "${wrapper}")
endforeach()
avatara_add_test(test_fuzz_corpus QUICK SOURCES test_fuzz_corpus.cpp ${avatara_replay_sources} LIBS avatara_motiondb avatara_runtime)
add_dependencies(test_fuzz_corpus avatara)

# Hostile inputs through the real command line (issue 17), each run bounded in time and memory.
avatara_add_test(test_hostile SOURCES test_hostile.cpp LIBS avatara_plugin_assimp SQLite::SQLite3)
add_dependencies(test_hostile avatara)
avatara_add_test(test_dialogue QUICK SOURCES test_dialogue.cpp LIBS avatara_dialogue avatara_motiondb avatara_plugin_opencc)
# The help desk served for real: its server as `avatara live-help`, WebSocket visitors, Chromium.
find_package(Qt6 REQUIRED COMPONENTS WebSockets Network Gui)
avatara_add_test(test_live_help SOURCES test_live_help.cpp LIBS avatara_live_help_core avatara_plugin_espeak Qt6::WebSockets Qt6::Network Qt6::Gui)
add_dependencies(test_live_help avatara avatara-live-help)
# Its Firefox visit starts an Xvfb (xvfb-run -a): one at a time with the OpenGL suites'.
set_tests_properties(test_live_help PROPERTIES RESOURCE_LOCK xvfb)
avatara_add_test(test_physics QUICK SOURCES test_physics.cpp LIBS avatara_runtime)
