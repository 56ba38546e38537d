# cmake -DBUILD=... -DSOURCE=... -DWORK=... -P check_install.cmake
# Installs the build into a fresh prefix, builds a program outside the tree against the CMake
# package and another against the pkg-config file, runs both, and checks what they print.
file(REMOVE_RECURSE "${WORK}")
set(prefix "${WORK}/prefix")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${prefix}" RESULT_VARIABLE failed OUTPUT_QUIET)
if(failed)
  message(FATAL_ERROR "cmake --install failed")
endif()
foreach(file bin/avatara bin/avatara-editor include/avatara/runtime/core/result.h include/avatara/runtime/core/build_config.h
             lib/cmake/Avatara/AvataraConfig.cmake lib/pkgconfig/avatara.pc share/avatara/samples/avatars/makehuman/avatar.xml)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "the install lacks ${file}")
  endif()
endforeach()

# A sanitized build installs sanitized libraries: their consumers link the sanitizers' runtime.
set(sanitizers)
if(SANITIZE)
  set(sanitizers -fsanitize=address,undefined)
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE}/tests/install/consumer" -B "${WORK}/consumer" -G Ninja
                        "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_EXE_LINKER_FLAGS=${sanitizers}"
                        RESULT_VARIABLE failed OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(failed)
  message(FATAL_ERROR "configuring against find_package(Avatara) failed:\n${log}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK}/consumer" RESULT_VARIABLE failed OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(failed)
  message(FATAL_ERROR "building against find_package(Avatara) failed:\n${log}")
endif()

find_program(CXX NAMES c++ g++ REQUIRED)
execute_process(COMMAND "${CMAKE_COMMAND}" -E env "PKG_CONFIG_PATH=${prefix}/lib/pkgconfig" pkg-config --cflags --libs avatara
                OUTPUT_VARIABLE flags RESULT_VARIABLE failed)
if(failed)
  message(FATAL_ERROR "pkg-config does not know avatara")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
execute_process(COMMAND "${CXX}" "${SOURCE}/tests/install/consumer/main.cpp" -o "${WORK}/consumer-pc" ${flags} ${sanitizers}
                RESULT_VARIABLE failed ERROR_VARIABLE log)
if(failed)
  message(FATAL_ERROR "building with pkg-config's flags failed:\n${log}")
endif()

foreach(program "${WORK}/consumer/consumer" "${WORK}/consumer-pc")
  execute_process(COMMAND "${program}" RESULT_VARIABLE failed OUTPUT_VARIABLE out)
  if(failed OR NOT out MATCHES "ni3 men5 hao3 \\| spoken")
    message(FATAL_ERROR "${program} printed '${out}' (exit ${failed})")
  endif()
endforeach()
execute_process(COMMAND "${WORK}/consumer/consumer-gltf" "${prefix}/share/avatara/samples/avatars/makehuman/avatar.xml" "${WORK}/sample.glb"
                RESULT_VARIABLE failed OUTPUT_VARIABLE gltf)
if(failed OR NOT gltf MATCHES "glb [0-9]+ bytes, [0-9]+ morph targets")
  message(FATAL_ERROR "consumer-gltf printed '${gltf}' (exit ${failed})")
endif()
message(STATUS "installed, found, built and run: ${out}${gltf}")
