# The editor (Tiled's layout: libtiled + tiledapp). avatara_editor holds everything, so tests
# and benchmarks drive the same widgets; avatara-editor only parses its command line.
find_package(Qt6 REQUIRED COMPONENTS Widgets Multimedia)

avatara_add_library(avatara_editor
  application.cpp
  editor_state.cpp
  main_window.cpp
  screenshot.cpp
  annotation/annotation_timeline.cpp
  annotation/clip_table_model.cpp
  annotation/unit_table_model.cpp
  commands/add_muscle_command.cpp
  commands/clip_edit_command.cpp
  commands/change_muscle_value_command.cpp
  commands/edit_expression_command.cpp
  commands/edit_rotator_command.cpp
  commands/edit_viseme_command.cpp
  commands/edit_sphincter_command.cpp
  commands/move_landmark_command.cpp
  commands/move_marker_command.cpp
  commands/move_muscle_end_command.cpp
  commands/muscle_command.cpp
  commands/paint_region_command.cpp
  commands/recover_command.cpp
  commands/remove_muscle_command.cpp
  commands/replace_layout_command.cpp
  commands/set_mirroring_command.cpp
  document/avatar_document.cpp
  document/background_write.cpp
  document/motion_document.cpp
  panels/annotation_panel.cpp
  panels/clips_panel.cpp
  panels/expression_panel.cpp
  panels/issues_panel.cpp
  panels/muscle_list_model.cpp
  panels/muscle_panel.cpp
  panels/preview_panel.cpp
  panels/region_panel.cpp
  panels/rotator_panel.cpp
  panels/transitions_panel.cpp
  preview/performance_preview.cpp
  preview/speech_sound.cpp
  preview/timeline_view.cpp
  tools/muscle_drag.cpp
  tools/landmark_tool.cpp
  tools/marker_tool.cpp
  tools/muscle_tool.cpp
  tools/pivot_tool.cpp
  tools/sphincter_tool.cpp
  tools/region_brush_tool.cpp
  tools/region_shape_tool.cpp
  tools/select_tool.cpp
  tools/tool.cpp
  tools/tool_manager.cpp
  viewport/muscle_gizmo.cpp
  viewport/orbit_camera.cpp
  viewport/viewport.cpp
  # headers with Q_OBJECT, for moc
  annotation/annotation_timeline.h
  annotation/clip_table_model.h
  annotation/unit_table_model.h
  document/avatar_document.h
  document/motion_document.h
  panels/annotation_panel.h
  panels/clips_panel.h
  editor_state.h
  main_window.h
  panels/expression_panel.h
  panels/issues_panel.h
  panels/muscle_list_model.h
  panels/muscle_panel.h
  panels/preview_panel.h
  panels/region_panel.h
  panels/rotator_panel.h
  panels/transitions_panel.h
  preview/performance_preview.h
  preview/speech_sound.h
  preview/timeline_view.h
  tools/tool_manager.h
  viewport/viewport.h
)
set_target_properties(avatara_editor PROPERTIES AUTOMOC ON)
target_link_libraries(avatara_editor
  PUBLIC avatara_runtime avatara_motiondb Qt6::Widgets
  PRIVATE avatara_package avatara_plugin_gltf avatara_plugin_openmesh avatara_render Qt6::Multimedia avatara_plugin_assimp avatara_plugin_espeak avatara_plugin_opencc avatara_plugin_ffmpeg avatara_plugin_pocketsphinx Qt6::OpenGL)

add_executable(avatara-editor app/main.cpp)
target_link_libraries(avatara-editor PRIVATE avatara_editor)
avatara_configure_target(avatara-editor)
