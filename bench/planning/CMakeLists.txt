# Planning benchmarks: one paper task, a 100-task demonstration, with recognition alone as the baseline;
# the collision-free transport (free_path_bench).
apo_benchmark(planner_bench SOURCES planner_bench.cpp DEPS apo::planning apo::pipeline)
# The collision-free transport: the paper's safe-height path kept, the shelf's planned by OMPL.
apo_benchmark(free_path_bench SOURCES free_path_bench.cpp DEPS apo::demons apo::planning apo::pipeline)
