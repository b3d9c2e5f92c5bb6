# Rendering speed of the simulator (target: >= 200 frames/s for lab with ground truth, one core).
aibo_bench(bench_host_sim SOURCES bench_render.cpp LIBS aibo_sim_core)
