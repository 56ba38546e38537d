# The `avatara` command: git-style subcommands over the libraries, kept thin.
add_executable(avatara
  main.cpp
  body_commands.cpp
  body_language.cpp
  bvh_command.cpp
  clip_source.cpp
  db_command.cpp
  command_line.cpp
  face_command.cpp
  info_command.cpp
  obj_writer.cpp
  performance.cpp
  render_command.cpp
  say_command.cpp
  video.cpp
)
target_link_libraries(avatara PRIVATE avatara_runtime avatara_motiondb avatara_render avatara_plugin_assimp avatara_plugin_espeak Qt6::Core)
avatara_configure_target(avatara)
