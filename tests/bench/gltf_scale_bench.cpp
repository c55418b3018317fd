// gltf_scale_bench: load time against the number of primitives and of nodes, at 10k, 100k and 1M, to
// show the loader's work grows linearly (before, 200 000 primitives took 95 s and a million nodes
// instancing one triangle rendered for minutes). Each document is one triangle in a data URI and
//   primitives/N: one mesh of N primitives, all drawing that triangle;
//   nodes/N:      N root nodes (each moved) instancing a one-primitive mesh.
// Time per load is parse + validate + extraction (load_model_from_memory); the items/s column is
// primitives or nodes per second, which stays flat when the work is linear.
#include <cstdio>
#include <fstream>
#include <string>

#include <benchmark/benchmark.h>

#include "gltf/load_model.h"

namespace {

const char* kHeader =
    R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)"
    R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],"bufferViews":[{"buffer":0,"byteLength":36}],)"
    R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],)";

std::string many_primitives(int n) {
  std::string doc = std::string(kHeader) + R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],"meshes":[{"primitives":[)";
  for (int i = 0; i < n; ++i) doc += std::string(i ? "," : "") + R"({"attributes":{"POSITION":0}})";
  return doc + "]}]}";
}

std::string many_nodes(int n) {
  std::string nodes, roots;
  for (int i = 0; i < n; ++i) {
    nodes += std::string(i ? "," : "") + R"({"mesh":0,"translation":[)" + std::to_string(i % 1000) + "," +
             std::to_string(i / 1000) + ",0]}";
    roots += std::string(i ? "," : "") + std::to_string(i);
  }
  return std::string(kHeader) + R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"scenes":[{"nodes":[)" +
         roots + "]}],\"nodes\":[" + nodes + "]}";
}

void load(benchmark::State& state, const std::string& doc) {
  for (auto _ : state) {
    const qv::Expected<qv::LoadedModel> result =
        qv::load_model_from_memory(reinterpret_cast<const std::uint8_t*>(doc.data()), doc.size(), "bench");
    if (!result.has_value()) {
      state.SkipWithError(result.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(result->mesh.indices.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["MB"] = double(doc.size()) / 1e6;
}

void primitives(benchmark::State& state) { load(state, many_primitives(int(state.range(0)))); }
void nodes(benchmark::State& state) { load(state, many_nodes(int(state.range(0)))); }

BENCHMARK(primitives)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(nodes)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->MinTime(0.5);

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
