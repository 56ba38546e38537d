# avatara-live-help: the help desk of the paper's application. Its core (the desk, the packets,
# the behaviour clips, the static files, the console) has no Qt; the server and the sessions
# are Qt's HTTP server and WebSockets (Debian's qt6-httpserver-dev, qt6-websockets-dev).
find_package(Qt6 6.4 REQUIRED COMPONENTS Core HttpServer WebSockets)

avatara_add_library(avatara_live_help_core
  behaviour_clips.cpp
  clip_packet.cpp
  console.cpp
  desk.cpp
  static_files.cpp
  voice_input.cpp
)
target_link_libraries(avatara_live_help_core PUBLIC avatara_dialogue avatara_plugin_gltf
                      PRIVATE avatara_motiondb avatara_package avatara_plugin_assimp avatara_plugin_espeak avatara_plugin_opencc
                              avatara_plugin_pocketsphinx)

add_executable(avatara-live-help main.cpp server.cpp visitor_session.cpp)
set_target_properties(avatara-live-help PROPERTIES AUTOMOC ON)
target_compile_definitions(avatara-live-help PRIVATE AVATARA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(avatara-live-help PRIVATE avatara_live_help_core avatara_cli_support Qt6::Core Qt6::HttpServer Qt6::WebSockets)
avatara_configure_target(avatara-live-help)
