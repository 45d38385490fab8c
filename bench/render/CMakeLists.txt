pushsim_add_bench(render_bench SOURCES render_bench.cpp bench_scene.cpp LIBS pushsim_engine)
