// vertex_order_bench: does meshoptimizer's drawing order (mesh/mesh_optimize.h) speed up the bare draw on
// llvmpipe? UV spheres of 100k and 1M triangles at 1280x720 under OSMesa, each in two index orders:
// as generated (rings of quads, already local) and with its triangles shuffled (what a scan or a
// merged CAD export can look like).
//   BM_VertexOrder/N/shuffled  the original and the optimised mesh drawn alternately, frame by frame (both
//                              under the same load): original_ms, optimised_ms, their ratio, and the
//                              vertex cache's transformed vertices per triangle (ACMR, meshoptimizer's
//                              FIFO model of 16 entries) before and after
//   BM_OptimizeCost/N/shuffled optimize_for_drawing itself on a copy of the mesh (the copy not timed)
// A frame is glClear + MeshRenderer::draw (PBR, the picture's default) + glFinish, as frame_bench's
// BM_BareDraw. Times are wall clock: llvmpipe rasterises on its own threads.
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <utility>

#include <benchmark/benchmark.h>
#include <meshoptimizer.h>

#include "mesh/mesh_optimize.h"
#include "mesh/shapes.h"
#include "platform/osmesa_context.h"
#include "render/frame_target.h"
#include "render/gl_loader.h"
#include "render/gpu_mesh.h"
#include "render/mesh_renderer.h"
#include "viewer/camera.h"
#include "viewer/viewer.h"

namespace {

constexpr int kWidth = 1280, kHeight = 720;

std::unique_ptr<qv::OsmesaContext>& context() {
  static std::unique_ptr<qv::OsmesaContext> c;
  return c;
}

// The sphere's triangles in a fixed pseudo-random order; each triangle keeps its own vertex order.
qv::MeshData shuffled(qv::MeshData mesh) {
  const std::size_t triangles = mesh.indices.size() / 3;
  std::mt19937 random(15);
  for (std::size_t i = triangles; i > 1; --i) {
    const std::size_t j = std::uniform_int_distribution<std::size_t>(0, i - 1)(random);
    for (int k = 0; k < 3; ++k) std::swap(mesh.indices[3 * (i - 1) + k], mesh.indices[3 * j + k]);
  }
  return mesh;
}

const qv::MeshData& mesh(std::size_t triangles, bool shuffle) {
  static std::map<std::pair<std::size_t, bool>, qv::MeshData> cache;
  const auto key = std::make_pair(triangles, shuffle);
  auto it = cache.find(key);
  if (it == cache.end()) {
    qv::MeshData made = qv::make_uv_sphere(triangles);
    it = cache.emplace(key, shuffle ? shuffled(std::move(made)) : std::move(made)).first;
  }
  return it->second;
}

double acmr(const qv::MeshData& m) {
  return meshopt_analyzeVertexCache(m.indices.data(), m.indices.size(), m.positions.size(), 16, 0, 0).acmr;
}

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

class Scene {
 public:
  explicit Scene(const qv::MeshData& original) {
    if (const qv::Expected<void> ready = renderer_.init(); !ready) {
      error_ = ready.error().message;
      return;
    }
    qv::MeshData optimised = original;
    qv::optimize_for_drawing(optimised);
    acmr_before_ = acmr(original);
    acmr_after_ = acmr(optimised);
    original_.upload(original);
    optimised_.upload(optimised);
    const qv::CameraView camera = qv::frame_camera(original.bounds, qv::CameraState{}, glm::ivec2(kWidth, kHeight));
    params_.pivot = original.bounds.center;
    params_.view = camera.view;
    params_.projection = camera.projection;
    params_.eye_world = camera.eye;
    for (int k = 0; k < 3; ++k) {  // shader variants compiled, buffers at their size
      frame(original_);
      frame(optimised_);
    }
  }
  const std::string& error() const { return error_; }
  double acmr_before() const { return acmr_before_; }
  double acmr_after() const { return acmr_after_; }

  // Milliseconds for one frame of `gpu`, turning about +y as the bare draw of frame_bench does.
  double frame(const qv::GpuMesh& gpu) {
    params_.orientation = glm::angleAxis(0.01f * static_cast<float>(i_++), glm::vec3(0.0f, 1.0f, 0.0f));
    const auto t0 = std::chrono::steady_clock::now();
    qv::begin_frame({kWidth, kHeight}, qv::ViewerSettings{}.background);
    renderer_.draw(gpu, params_);
    qv::finish_frame();
    return elapsed_ms(t0);
  }
  const qv::GpuMesh& original() const { return original_; }
  const qv::GpuMesh& optimised() const { return optimised_; }

 private:
  std::string error_;
  qv::MeshRenderer renderer_;
  qv::GpuMesh original_, optimised_;
  qv::MeshDrawParams params_;
  double acmr_before_ = 0.0, acmr_after_ = 0.0;
  long i_ = 0;
};

void BM_VertexOrder(benchmark::State& state) {
  Scene scene(mesh(static_cast<std::size_t>(state.range(0)), state.range(1) != 0));
  if (!scene.error().empty()) return state.SkipWithError(scene.error().c_str());
  double original_ms = 0.0, optimised_ms = 0.0;
  for (auto _ : state) {
    original_ms += scene.frame(scene.original());
    optimised_ms += scene.frame(scene.optimised());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["original_ms"] = original_ms / n;
  state.counters["optimised_ms"] = optimised_ms / n;
  state.counters["ratio"] = original_ms > 0.0 ? optimised_ms / original_ms : 0.0;
  state.counters["acmr_original"] = scene.acmr_before();
  state.counters["acmr_optimised"] = scene.acmr_after();
  state.SetLabel(state.range(1) ? "shuffled" : "generated");
}

void BM_OptimizeCost(benchmark::State& state) {
  const qv::MeshData& original = mesh(static_cast<std::size_t>(state.range(0)), state.range(1) != 0);
  for (auto _ : state) {
    state.PauseTiming();
    qv::MeshData copy = original;
    state.ResumeTiming();
    qv::optimize_for_drawing(copy);
    benchmark::DoNotOptimize(copy.indices.data());
  }
  state.SetLabel(state.range(1) ? "shuffled" : "generated");
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  qv::Expected<std::unique_ptr<qv::OsmesaContext>> made = qv::OsmesaContext::create(kWidth, kHeight);
  if (!made) {
    std::fprintf(stderr, "vertex_order_bench: %s\n", made.error().message.c_str());
    return 1;
  }
  context() = std::move(*made);
  std::fprintf(stderr, "vertex_order_bench: OSMesa, %s, %dx%d\n", qv::gl_renderer_string().c_str(), kWidth, kHeight);
  for (auto* bench : {benchmark::RegisterBenchmark("BM_VertexOrder", BM_VertexOrder),
                      benchmark::RegisterBenchmark("BM_OptimizeCost", BM_OptimizeCost)}) {
    bench->ArgNames({"triangles", "shuffled"})
        ->ArgsProduct({{100'000, 1'000'000}, {0, 1}})
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MinTime(2.0);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  context().reset();
  return 0;
}
