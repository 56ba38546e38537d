# What the commands share (flags, loading an avatar, errors): `avatara` and `avatara-live-help`.
avatara_add_library(avatara_cli_support command_line.cpp)
target_link_libraries(avatara_cli_support PUBLIC avatara_runtime PRIVATE avatara_package avatara_plugin_assimp)

# The `avatara` command: git-style subcommands over the libraries, kept thin.
add_executable(avatara
  main.cpp
  bvh_command.cpp
  camera_file.cpp
  db_clips_command.cpp
  db_command.cpp
  db_elan_command.cpp
  db_graph_command.cpp
  db_support.cpp
  db_units_command.cpp
  export_command.cpp
  package_report.cpp
  unpack_command.cpp
  face_command.cpp
  info_command.cpp
  level_flag.cpp
  lipsync_command.cpp
  live_help_command.cpp
  performance.cpp
  play_command.cpp
  read_command.cpp
  recorded_speech.cpp
  render_command.cpp
  rig_command.cpp
  say_command.cpp
  schedule_command.cpp
)
target_link_libraries(avatara PRIVATE avatara_cli_support avatara_runtime avatara_motiondb avatara_package avatara_render avatara_plugin_assimp avatara_plugin_gltf avatara_plugin_espeak avatara_plugin_opencc
                                      avatara_plugin_ffmpeg avatara_plugin_pocketsphinx avatara_plugin_openmesh Qt6::Core)
avatara_configure_target(avatara)
