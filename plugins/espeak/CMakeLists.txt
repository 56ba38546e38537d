# Text-to-speech through libespeak-ng, implementing speech::TtsEngine.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ESPEAK_NG REQUIRED IMPORTED_TARGET espeak-ng)
avatara_add_library(avatara_plugin_espeak espeak_engine.cpp)
target_link_libraries(avatara_plugin_espeak PUBLIC avatara_runtime PRIVATE PkgConfig::ESPEAK_NG)
