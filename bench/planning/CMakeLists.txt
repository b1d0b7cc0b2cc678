# Planning benchmarks: one paper task, a 100-task demonstration, with recognition alone as the baseline.
apo_benchmark(planner_bench SOURCES planner_bench.cpp ${PROJECT_SOURCE_DIR}/engine/cli/standard_demons.cpp
  DEPS apo::planning)
