# The `avatara` command: git-style subcommands over the libraries, kept thin.
add_executable(avatara
  main.cpp
  bvh_command.cpp
  camera_file.cpp
  command_line.cpp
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
  lipsync_command.cpp
  performance.cpp
  play_command.cpp
  read_command.cpp
  recorded_speech.cpp
  render_command.cpp
  rig_command.cpp
  say_command.cpp
  schedule_command.cpp
)
target_link_libraries(avatara PRIVATE avatara_runtime avatara_motiondb avatara_package avatara_render avatara_plugin_assimp avatara_plugin_gltf avatara_plugin_espeak avatara_plugin_opencc
                                      avatara_plugin_ffmpeg avatara_plugin_pocketsphinx Qt6::Core)
avatara_configure_target(avatara)
