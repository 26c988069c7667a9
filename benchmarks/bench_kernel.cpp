// Kernel speed: MaxICS closed form per call, and the brute-force oracle at 1e-7 for the ratio.
#include <benchmark/benchmark.h>

#include <random>

#include "ics/kernel/max_ics.hpp"
#include "oracle.hpp"

using namespace ics::kernel;

namespace {
constexpr double kPi = 3.14159265358979323846;

struct Instance {
  Scene scene;
  int k;
  Vec2 dir;
};

/// Random convex 3..12-gons with random immobilizing grasps and releasing directions (seeded).
const std::vector<Instance>& instances() {
  static const std::vector<Instance> pool = [] {
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> U(-1, 1);
    std::vector<Instance> out;
    while (out.size() < 256) {
      Scene s;
      s.polygon = ics::oracle::random_convex_polygon(rng, 3 + static_cast<int>(out.size()) % 10);
      s.object_pose = {U(rng), U(rng), kPi * U(rng)};
      if (!ics::oracle::random_immobilizing_grasp(rng, s, 0.02 * (out.size() % 3))) continue;
      const int k = static_cast<int>(rng() % 3);
      const Vec2 outward = -rotate(s.object_pose.theta, inward_normal(s.polygon, s.contact_edges[k]));
      out.push_back({s, k, rotate(1.2 * U(rng), outward)});
    }
    return out;
  }();
  return pool;
}
}  // namespace

static void BM_MaxIcsClosedForm(benchmark::State& state) {
  const auto& pool = instances();
  size_t i = 0;
  for (auto _ : state) {
    const Instance& in = pool[i++ % pool.size()];
    benchmark::DoNotOptimize(max_ics(in.scene, in.k, in.dir).max_ics);
  }
}
BENCHMARK(BM_MaxIcsClosedForm);

/// Without scene validation: the closed form alone from a prebuilt frame.
static void BM_MaxIcsFromFrame(benchmark::State& state) {
  const auto& pool = instances();
  std::vector<CageFrame> frames;
  for (const auto& in : pool) frames.push_back(*make_cage_frame(in.scene));
  size_t i = 0;
  for (auto _ : state) {
    const size_t j = i++ % pool.size();
    const Instance& in = pool[j];
    benchmark::DoNotOptimize(max_ics(frames[j], in.scene.discs, in.scene.object_pose.theta, in.k, in.dir.normalized(), 1e-9).max_ics);
  }
}
BENCHMARK(BM_MaxIcsFromFrame);

static void BM_MaxIcsBruteForce1e7(benchmark::State& state) {
  const auto& pool = instances();
  size_t i = 0;
  for (auto _ : state) {
    const Instance& in = pool[i++ % pool.size()];
    benchmark::DoNotOptimize(ics::oracle::brute_force_max_ics(in.scene, in.k, in.dir.normalized(), 1e-3, 1e-7));
  }
}
BENCHMARK(BM_MaxIcsBruteForce1e7)->Unit(benchmark::kMillisecond)->Iterations(20);
