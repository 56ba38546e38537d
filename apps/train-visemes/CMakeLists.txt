# Speech with known viseme times (espeak-ng's synthetic speech, Debian's recorded voice prompts
# aligned with their transcripts) and the measures of a lip-sync against it: shared by the
# trainer, test_recorded_speech and the benchmarks.
find_package(ZLIB REQUIRED)
avatara_add_library(avatara_viseme_corpora viseme_corpora.cpp)
target_include_directories(avatara_viseme_corpora PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Eigen3 REQUIRED NO_MODULE)
target_link_libraries(avatara_viseme_corpora PUBLIC avatara_runtime PRIVATE avatara_plugin_ffmpeg avatara_plugin_pocketsphinx Eigen3::Eigen ZLIB::ZLIB)

# avatara-train-visemes: trains the frame classifier of recorded speech (make train) and
# measures a model (--evaluate).
add_executable(avatara-train-visemes main.cpp)
target_link_libraries(avatara-train-visemes PRIVATE avatara_viseme_corpora avatara_plugin_espeak avatara_plugin_ffmpeg avatara_plugin_pocketsphinx)
avatara_configure_target(avatara-train-visemes)
