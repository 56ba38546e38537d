# Fuzz targets for every reader of user data (docs/limits.md), built with clang's libFuzzer
# when AVATARA_FUZZ is on (`make fuzz` configures build-fuzz with clang, ASan and UBSan for all
# code, so coverage reaches into the libraries). The test build replays tests/corpus through
# the same functions (tests/CMakeLists.txt: test_fuzz_corpus).
set(AVATARA_FUZZ_TARGETS bvh face script control_protocol description motion_database eaf PARENT_SCOPE)
foreach(target bvh face script control_protocol description motion_database eaf)
  add_executable(fuzz_${target} ${target}_fuzzer.cpp)
  target_include_directories(fuzz_${target} PRIVATE "${PROJECT_SOURCE_DIR}")
  target_compile_definitions(fuzz_${target} PRIVATE AVATARA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(fuzz_${target} PRIVATE avatara_motiondb avatara_runtime)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  list(APPEND avatara_fuzzers fuzz_${target})
endforeach()
add_custom_target(avatara_fuzzers DEPENDS ${avatara_fuzzers})
