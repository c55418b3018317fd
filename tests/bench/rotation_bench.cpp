// rotation_bench: the cost of rotating a vector and of concatenating two rotations, as a 3x3 matrix, a unit
// quaternion and axis + angle (float, as the viewer uses them), printed beside the lecture's (G. Zachmann,
// "Rotationen", Computer-Graphik I, University of Bremen) FLOP counts:
//   rotate a vector:  matrix 15 (9 mul + 6 add), quaternion 30, axis + angle 40 (Rodrigues, sin/cos known)
//   concatenate:      matrix 45 (27 mul + 18 add), quaternion 28 (16 mul + 12 add), axis + angle: no
//                     closed form; here through quaternions (convert, multiply, convert back)
// The operations are math/rotation_ops.h, the code `quatview rotation flops` counts exactly (docs/performance.md).
// Each iteration walks a ring of 1024 random inputs so the compiler cannot fold the work away.
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/gtc/quaternion.hpp>

#include "math/flop_count.h"
#include "math/rotation_ops.h"

namespace {

constexpr int kRing = 1024;

struct AxisAngleF {
  glm::vec3 axis;  // unit
  float angle_rad;
  float cos_angle, sin_angle;  // precomputed, as the lecture's 40-FLOP count assumes
};

struct Inputs {
  std::vector<glm::quat> quats;
  std::vector<glm::mat3> matrices;
  std::vector<AxisAngleF> axis_angles;
  std::vector<glm::vec3> vectors;
};

const Inputs& inputs() {
  static const Inputs in = [] {
    Inputs out;
    std::mt19937 rng(42);
    std::normal_distribution<float> normal(0.0f, 1.0f);
    for (int i = 0; i < kRing; ++i) {
      glm::quat q = glm::normalize(glm::quat(normal(rng), normal(rng), normal(rng), normal(rng)));
      out.quats.push_back(q);
      out.matrices.push_back(glm::mat3_cast(q));
      float angle = glm::angle(q);
      out.axis_angles.push_back({glm::axis(q), angle, std::cos(angle), std::sin(angle)});
      out.vectors.emplace_back(normal(rng), normal(rng), normal(rng));
    }
    return out;
  }();
  return in;
}

// lecture_flops: the FLOP count G. Zachmann, "Rotationen" (Computer-Graphik I, University of Bremen) gives
// for the operation in its comparison table; 0 where the lecture gives none.
void set_counters(benchmark::State& state, double lecture_flops) {
  state.SetItemsProcessed(state.iterations());
  if (lecture_flops > 0) state.counters["lecture_flops"] = lecture_flops;
}

// --- Rotate a vector ---

void BM_rotate_matrix(benchmark::State& state) {
  const Inputs& in = inputs();
  int i = 0;
  for (auto _ : state) {
    glm::vec3 r = qv::rotate_by_matrix(in.matrices[i], in.vectors[i]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & (kRing - 1);
  }
  set_counters(state, 15);
}

void BM_rotate_quaternion(benchmark::State& state) {
  // glm::quat * vec3: v + 2 w (u x v) + 2 u x (u x v), the usual optimised sandwich.
  const Inputs& in = inputs();
  int i = 0;
  for (auto _ : state) {
    glm::vec3 r = qv::rotate_by_quaternion(in.quats[i], in.vectors[i]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & (kRing - 1);
  }
  set_counters(state, 30);
}

void BM_rotate_quaternion_sandwich(benchmark::State& state) {
  // The literal q (0, v) q*: two Hamilton products.
  const Inputs& in = inputs();
  int i = 0;
  for (auto _ : state) {
    glm::vec3 r = qv::rotate_by_quaternion_sandwich(in.quats[i], in.vectors[i]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & (kRing - 1);
  }
  set_counters(state, 0);
}

void BM_rotate_axis_angle(benchmark::State& state) {
  // The lecture's v + sin r x v + (1 - cos) r x (r x v).
  const Inputs& in = inputs();
  int i = 0;
  for (auto _ : state) {
    const AxisAngleF& a = in.axis_angles[i];
    const glm::vec3& v = in.vectors[i];
    glm::vec3 r = qv::rotate_by_axis_angle(a.axis, a.cos_angle, a.sin_angle, v);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & (kRing - 1);
  }
  set_counters(state, 40);
}

// --- Concatenate two rotations ---

void BM_concatenate_matrix(benchmark::State& state) {
  const Inputs& in = inputs();
  int i = 0;
  for (auto _ : state) {
    glm::mat3 r = qv::concatenate_matrices(in.matrices[i], in.matrices[(i + 1) & (kRing - 1)]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & (kRing - 1);
  }
  set_counters(state, 45);
}

void BM_concatenate_quaternion(benchmark::State& state) {
  const Inputs& in = inputs();
  int i = 0;
  for (auto _ : state) {
    glm::quat r = qv::concatenate_quaternions(in.quats[i], in.quats[(i + 1) & (kRing - 1)]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & (kRing - 1);
  }
  set_counters(state, 28);
}

void BM_concatenate_axis_angle_via_quaternion(benchmark::State& state) {
  const Inputs& in = inputs();
  int i = 0;
  for (auto _ : state) {
    const AxisAngleF& a = in.axis_angles[i];
    const AxisAngleF& b = in.axis_angles[(i + 1) & (kRing - 1)];
    glm::quat q = glm::angleAxis(a.angle_rad, a.axis) * glm::angleAxis(b.angle_rad, b.axis);
    AxisAngleF r{glm::axis(q), glm::angle(q), 0.0f, 0.0f};
    benchmark::DoNotOptimize(r);
    i = (i + 1) & (kRing - 1);
  }
  set_counters(state, 0);
}

BENCHMARK(BM_rotate_matrix);
BENCHMARK(BM_rotate_quaternion);
BENCHMARK(BM_rotate_quaternion_sandwich);
BENCHMARK(BM_rotate_axis_angle);
BENCHMARK(BM_concatenate_matrix);
BENCHMARK(BM_concatenate_quaternion);
BENCHMARK(BM_concatenate_axis_angle_via_quaternion);

}  // namespace

// Keeps each run's CPU time so main can print it beside the lecture's FLOP counts.
class TableReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) cpu_ns[run.benchmark_name()] = run.GetAdjustedCPUTime();
  }
  std::map<std::string, double> cpu_ns;
};

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  TableReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  auto ns = [&](const char* name) {
    auto it = reporter.cpu_ns.find(name);
    char buf[32];
    if (it == reporter.cpu_ns.end()) return std::string("    -");
    std::snprintf(buf, sizeof buf, "%5.2f", it->second);
    return std::string(buf);
  };
  std::map<std::string, long long> counted;
  for (const qv::OperationFlops& op : qv::count_rotation_flops()) counted[op.key] = op.counted.total();
  std::printf("\nFLOPs (the lecture's / counted by quatview rotation flops) beside CPU ns per operation (float):\n");
  std::printf("                  rotate a vector         concatenate two\n");
  std::printf("                  FLOPs    ns             FLOPs    ns\n");
  std::printf("  3x3 matrix      15/%-3lld %s             45/%-3lld %s\n", counted["matrix_vector"],
              ns("BM_rotate_matrix").c_str(), counted["matrix_concatenation"], ns("BM_concatenate_matrix").c_str());
  std::printf("  quaternion      30/%-3lld %s             28/%-3lld %s\n", counted["quaternion_vector"],
              ns("BM_rotate_quaternion").c_str(), counted["quaternion_product"],
              ns("BM_concatenate_quaternion").c_str());
  std::printf("  axis + angle    40/%-3lld %s              -     %s  (no closed form: via quaternions)\n",
              counted["axis_angle_vector"], ns("BM_rotate_axis_angle").c_str(),
              ns("BM_concatenate_axis_angle_via_quaternion").c_str());
  std::printf("  q v q* literal   -/%-3lld %s\n", counted["quaternion_sandwich"],
              ns("BM_rotate_quaternion_sandwich").c_str());
  std::printf("Timings on a shared machine vary by up to 2x between runs; compare ratios, not absolutes.\n");
  return 0;
}
