// mesh_lod_bench: build_lod_levels (mesh/mesh_lod.h) with the default targets (200,000 and 50,000) on UV
// spheres of 1M and 200k triangles: the time from a loaded model to its interaction levels. The counters
// are each level's triangles and error (percent of the radius); the 200k sphere is within 1.25 times the
// first target, so it gets the 50,000 level only (level 1 is then 0).
#include <fstream>
#include <string>

#include <benchmark/benchmark.h>

#include "mesh/mesh_lod.h"
#include "mesh/shapes.h"

namespace {

void build_levels(benchmark::State& state) {
  const qv::MeshData sphere = qv::make_uv_sphere(static_cast<std::size_t>(state.range(0)));
  qv::LodSet set;
  for (auto _ : state) {
    set = qv::build_lod_levels(sphere);
    benchmark::DoNotOptimize(set.levels.data());
  }
  if (set.levels.empty()) {
    state.SkipWithError(set.note.c_str());
    return;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(sphere.triangle_count()));
  state.counters["triangles"] = static_cast<double>(sphere.triangle_count());
  for (std::size_t i = 0; i < 2; ++i) {
    const bool made = i < set.levels.size();
    state.counters["level" + std::to_string(i)] = made ? static_cast<double>(set.levels[i].triangle_count()) : 0.0;
    state.counters["error" + std::to_string(i) + "_pct"] = made ? 100.0 * set.levels[i].error : 0.0;
  }
}

BENCHMARK(build_levels)->Arg(1'000'000)->Arg(200'000)->Unit(benchmark::kMillisecond)->MinTime(2.0);

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("cpu_model", cpu_model());
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
