# Benchmarks of the frame engine; bench/frames/compare_clips.sh runs them beside the same work in CLIPS.
apo_benchmark(frames_working_state_bench SOURCES working_state_bench.cpp DEPS apo::frames)
apo_benchmark(frames_knowledge_base_bench SOURCES knowledge_base_bench.cpp DEPS apo::frames)
apo_benchmark(frames_large_input_bench SOURCES large_input_bench.cpp DEPS apo::frames)
