# libavatara_render: OpenGL 3.3 core drawing of evaluated avatar frames, through Qt6::OpenGL.
avatara_add_library(avatara_render
  avatar_drawable.cpp
  region_paint.cpp
  camera.cpp
  contact_sheet.cpp
  face_sheet.cpp
  frame_recorder.cpp
  frame_sink.cpp
  image.cpp
  occlusion_bake.cpp
  offscreen_renderer.cpp
  virtual_display.cpp
  shaders.cpp
)
target_link_libraries(avatara_render PUBLIC avatara_runtime PRIVATE Qt6::Gui Qt6::OpenGL)
