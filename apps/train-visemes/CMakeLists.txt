# avatara-train-visemes: trains the frame classifier of recorded speech (make train).
add_executable(avatara-train-visemes main.cpp)
target_link_libraries(avatara-train-visemes PRIVATE avatara_runtime avatara_plugin_espeak avatara_plugin_ffmpeg)
avatara_configure_target(avatara-train-visemes)
