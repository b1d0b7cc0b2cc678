# Planning benchmarks: one paper task, a 100-task demonstration, with recognition alone as the baseline.
apo_benchmark(planner_bench SOURCES planner_bench.cpp DEPS apo::planning apo::pipeline)
