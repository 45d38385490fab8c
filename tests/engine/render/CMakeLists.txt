pushsim_add_test(engine_render_tests
  SOURCES
    camera_test.cpp
    draw_list_test.cpp
    edge_aa_test.cpp
    egl_context_test.cpp
    ffmpeg_video_sink_test.cpp
    frame_clock_test.cpp
    frame_geometry_test.cpp
    gl_renderer_test.cpp
    image_test.cpp
    mesh_data_test.cpp
    mesh_library_test.cpp
    mesh_loader_test.cpp
    model_visuals_test.cpp
    png_sequence_sink_test.cpp
    text_batch_test.cpp
  LIBS pushsim_engine)
