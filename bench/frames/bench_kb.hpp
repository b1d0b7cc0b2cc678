// The hierarchy the frame benchmarks use, the same as bench/frames/clips/frames_bench.clp builds in CLIPS:
//   l0 (15 slots s0..s14 with values) <- l1 <- l2 <- l3 <- l4 <- l5   (five levels of inheritance)
//   demo (15 slots: p0..p4 values, d0..d9 each filled by demon `plus-one` from a value slot)
#pragma once

#include <string>

#include "engine/frames/demon_context.hpp"
#include "engine/frames/demon_registry.hpp"

namespace apo::frames::bench {

inline std::string hierarchy_yaml() {
  std::string y = "frame: l0\nslots:\n";
  for (int i = 0; i < 15; ++i) y += "  s" + std::to_string(i) + ": " + std::to_string(i) + "\n";
  for (int level = 1; level <= 5; ++level) {
    y += "---\nframe: l" + std::to_string(level) + "\nis-a: l" + std::to_string(level - 1) + "\n";
  }
  y += "---\nframe: demo\nslots:\n";
  for (int i = 0; i < 5; ++i) y += "  p" + std::to_string(i) + ": " + std::to_string(i) + "\n";
  for (int i = 0; i < 10; ++i) {
    y += "  d" + std::to_string(i) + ": {if-needed: plus-one, args: {x: p" + std::to_string(i % 5) + "}}\n";
  }
  return y;
}

inline DemonRegistry bench_demons() {
  DemonRegistry r;
  r.add({"plus-one", {{"x"}}, "x + 1", [](DemonContext& c) { return Value(c.arg("x").get<double>() + 1); }});
  return r;
}

}  // namespace apo::frames::bench
