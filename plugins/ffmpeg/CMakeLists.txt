# Video through the ffmpeg program (raw frames over a pipe), implementing render::FrameSink;
# recorded sound in through it.
avatara_add_library(avatara_plugin_ffmpeg ffmpeg_video.cpp ffmpeg_audio.cpp)
target_link_libraries(avatara_plugin_ffmpeg PUBLIC avatara_render avatara_runtime)
