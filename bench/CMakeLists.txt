# Google Benchmark programs, one per published figure; `make bench` runs them under Xvfb.
find_package(benchmark CONFIG REQUIRED)

add_executable(avatara_bench bench_bvh.cpp bench_physics.cpp bench_export.cpp bench_face.cpp bench_frame.cpp bench_levels.cpp bench_load.cpp bench_motiondb.cpp bench_performance.cpp bench_render.cpp bench_recorded_speech.cpp bench_skinning.cpp bench_speech.cpp)
target_link_libraries(avatara_bench PRIVATE avatara_motiondb avatara_package avatara_render avatara_plugin_assimp avatara_plugin_gltf avatara_plugin_espeak avatara_plugin_opencc avatara_plugin_ffmpeg avatara_plugin_pocketsphinx avatara_plugin_openmesh assimp::assimp benchmark::benchmark_main)
target_compile_definitions(avatara_bench PRIVATE AVATARA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
avatara_configure_target(avatara_bench)

# The editor's viewport and picking, on its own: it needs a QApplication before any widget,
# and the render benchmarks above make a QGuiApplication.
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(avatara_editor_bench bench_editor.cpp)
target_link_libraries(avatara_editor_bench PRIVATE avatara_editor avatara_motiondb Qt6::Test benchmark::benchmark)
target_compile_definitions(avatara_editor_bench PRIVATE AVATARA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
avatara_configure_target(avatara_editor_bench)

# The live-help service: its desk in process, its voice input, and the real server under load.
find_package(Qt6 REQUIRED COMPONENTS Core WebSockets)
add_executable(avatara_live_help_bench bench_live_help.cpp)
target_link_libraries(avatara_live_help_bench PRIVATE avatara_live_help_core avatara_plugin_espeak Qt6::Core Qt6::WebSockets benchmark::benchmark_main)
target_compile_definitions(avatara_live_help_bench PRIVATE AVATARA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           AVATARA_LIVE_HELP_BINARY="$<TARGET_FILE:avatara-live-help>" AVATARA_BINARY="$<TARGET_FILE:avatara>")
add_dependencies(avatara_live_help_bench avatara-live-help avatara)
avatara_configure_target(avatara_live_help_bench)
