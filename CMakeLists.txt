cmake_minimum_required(VERSION 3.25)
project(Avatara VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(AVATARA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AVATARA_BUILD_TESTS "Build the QtTest suites" ON)
option(AVATARA_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(AVATARA_FUZZ "Build the libFuzzer targets (clang; make fuzz)" OFF)

# Where the toolkit looks for data files (meshes, textures, dictionaries) named by relative
# paths in avatar descriptions, after the description's own folder and $AVATARA_DATA_PATH.
# Debian installs assimp's test models, among them the MakeHuman mesh, under
# /usr/share/assimp/models, and Rime's pinyin dictionaries (hanzi → pinyin for Mandarin) under
# /usr/share/rime-data. The defaults are not cached, so a build folder configured before a
# folder was added still gets it; AVATARA_EXTRA_DATA_PATH adds folders of one's own.
set(AVATARA_EXTRA_DATA_PATH "" CACHE STRING "Colon-separated data folders searched before the system ones")
set(AVATARA_SYSTEM_DATA_PATH "${CMAKE_INSTALL_PREFIX}/share/avatara:/usr/share/avatara:/usr/share/assimp/models:/usr/share/rime-data")
if(AVATARA_EXTRA_DATA_PATH)
  set(AVATARA_SYSTEM_DATA_PATH "${AVATARA_EXTRA_DATA_PATH}:${AVATARA_SYSTEM_DATA_PATH}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(AvataraTargets)

find_package(glm CONFIG REQUIRED)
find_package(pugixml CONFIG REQUIRED)
find_package(assimp CONFIG REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui OpenGL)

# The layering rule, checked whenever a source changes (cmake/CheckLayering.cmake).
file(GLOB_RECURSE avatara_layered_sources CONFIGURE_DEPENDS
     runtime/*.h runtime/*.cpp motiondb/*.h motiondb/*.cpp dialogue/*.h dialogue/*.cpp render/*.h render/*.cpp plugins/*.h plugins/*.cpp)
add_custom_command(OUTPUT "${PROJECT_BINARY_DIR}/layering.stamp"
                   COMMAND "${CMAKE_COMMAND}" -DROOT=${PROJECT_SOURCE_DIR} -DSTAMP=${PROJECT_BINARY_DIR}/layering.stamp
                           -P "${PROJECT_SOURCE_DIR}/cmake/CheckLayering.cmake"
                   DEPENDS ${avatara_layered_sources} "${PROJECT_SOURCE_DIR}/cmake/CheckLayering.cmake"
                   COMMENT "Checking that lower layers include no higher one")
add_custom_target(avatara_layering ALL DEPENDS "${PROJECT_BINARY_DIR}/layering.stamp")

add_subdirectory(runtime)
add_subdirectory(motiondb)
add_subdirectory(dialogue)
add_subdirectory(package)
add_subdirectory(plugins)
add_subdirectory(render)
add_subdirectory(apps)
add_subdirectory(editor)

include(AvataraInstall)

if(AVATARA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AVATARA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(AVATARA_FUZZ)
  add_subdirectory(fuzz)
endif()
