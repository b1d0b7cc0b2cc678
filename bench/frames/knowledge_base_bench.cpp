// Loading a knowledge base of 10,000 frames from 100 files (target: under 1 s), against the baseline of
// yaml-cpp parsing the same files into nodes and doing nothing else, in the same run.
#include <benchmark/benchmark.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "engine/frames/knowledge_base.hpp"

namespace apo::frames {
namespace {

namespace fs = std::filesystem;

// 100 files of 100 frames, in chains of ten (each frame is-a the one before it, every tenth is-a a common
// root); five slots each, two with facets.
fs::path write_kb() {
  const fs::path dir = fs::temp_directory_path() / ("apo-bench-kb-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (int f = 0; f < 100; ++f) {
    std::ofstream out(dir / ("f" + std::to_string(f) + ".yaml"));
    if (f == 0) out << "frame: root\nslots:\n  a: 1\n---\n";
    for (int i = 0; i < 100; ++i) {
      const std::string name = "f" + std::to_string(f) + "-" + std::to_string(i);
      const std::string parent = i % 10 == 0 ? "root" : "f" + std::to_string(f) + "-" + std::to_string(i - 1);
      out << "frame: " << name << "\nis-a: " << parent << "\ndoc: frame " << name << "\nslots:\n"
          << "  x" << i << ": " << i << "\n  label: " << name << "\n  list: [1, 2, 3]\n"
          << "  distance: {default: 0.03, type: number}\n  goal: {if-needed: goal-pose, args: {from: "
             "label}}\n---\n";
    }
  }
  return dir;
}

void BM_LoadTenThousandFrames(benchmark::State& st) {
  const fs::path dir = write_kb();
  for (auto _ : st) {
    const KnowledgeBase kb = KnowledgeBase::load(dir);
    benchmark::DoNotOptimize(kb.size());
    if (kb.size() != 10001) st.SkipWithError("wrong frame count");
  }
  fs::remove_all(dir);
}
BENCHMARK(BM_LoadTenThousandFrames)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_YamlCppParseOnlyBaseline(benchmark::State& st) {
  const fs::path dir = write_kb();
  for (auto _ : st) {
    std::size_t documents = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
      for (const auto& node : YAML::LoadAllFromFile(entry.path().string())) documents += node.IsMap() ? 1 : 0;
    }
    benchmark::DoNotOptimize(documents);
    if (documents != 10001) st.SkipWithError("wrong document count");
  }
  fs::remove_all(dir);
}
BENCHMARK(BM_YamlCppParseOnlyBaseline)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace apo::frames

BENCHMARK_MAIN();
