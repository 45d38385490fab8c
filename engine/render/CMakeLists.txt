# engine/render: plain-data Scene -> OpenGL 3.3 core renderer, headless EGL context, frame
# sinks. GL comes from libOpenGL (glvnd), EGL from libEGL; no GLFW or ImGui here.
target_sources(pushsim_engine PRIVATE
  camera.cpp
  draw_list.cpp
  edge_aa.cpp
  egl_context.cpp
  ffmpeg_video_sink.cpp
  frame_clock.cpp
  frame_geometry.cpp
  frame_pipeline.cpp
  gl_program.cpp
  gl_renderer.cpp
  gl_shaders.cpp
  image.cpp
  mesh_data.cpp
  mesh_library.cpp
  mesh_loader.cpp
  model_visuals.cpp
  png_sequence_sink.cpp
  scene.cpp
  text_batch.cpp)
