// The complete criterion's cost: the static test, the complete MaxICS against the ICS one, escape paths.
#include <benchmark/benchmark.h>

#include <random>

#include "flood_cage.hpp"
#include "ics/kernel/escape.hpp"
#include "ics/kernel/max_ics.hpp"
#include "oracle.hpp"
#include "release_pool.hpp"

using namespace ics::kernel;

namespace {
using Instance = ics::bench::Release;

const std::vector<Instance>& instances() {
  static const std::vector<Instance> pool = ics::bench::release_pool();
  return pool;
}

/// The same grasps loosened halfway to their ICS MaxICS (a static configuration with a hole).
const std::vector<Scene>& loosened() {
  static const std::vector<Scene> pool = [] {
    std::vector<Scene> out;
    for (const Instance& in : instances()) {
      const MaxIcsResult m = max_ics(in.scene, in.k, in.dir);
      if (m.status != MaxIcsStatus::Ok) continue;
      Scene s = in.scene;
      s.discs[in.k] += 0.5 * m.max_ics * in.dir.normalized();
      out.push_back(s);
    }
    return out;
  }();
  return pool;
}
}  // namespace

static void BM_CompleteCagedStatic(benchmark::State& state) {
  const auto& pool = loosened();
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(caged(pool[i++ % pool.size()]).margin);
}
BENCHMARK(BM_CompleteCagedStatic)->Unit(benchmark::kMicrosecond);

static void BM_MaxIcsIcsCriterion(benchmark::State& state) {
  const auto& pool = instances();
  size_t i = 0;
  for (auto _ : state) {
    const Instance& in = pool[i++ % pool.size()];
    benchmark::DoNotOptimize(max_ics(in.scene, in.k, in.dir).max_ics);
  }
}
BENCHMARK(BM_MaxIcsIcsCriterion)->Unit(benchmark::kMicrosecond);

/// The whole pool per iteration (the per-instance cost varies by 100x: merges through necks).
static void BM_MaxIcsCompleteCriterion48(benchmark::State& state) {
  const auto& pool = instances();
  long evaluations = 0;
  for (auto _ : state) {
    evaluations = 0;
    for (const Instance& in : pool) {
      const CompleteMaxIcs m = max_ics_complete(in.scene, in.k, in.dir);
      evaluations += m.evaluations;
      benchmark::DoNotOptimize(m.max_ics);
    }
  }
  state.counters["evaluations"] = static_cast<double>(evaluations);  // jam margins, the whole pool
}
BENCHMARK(BM_MaxIcsCompleteCriterion48)->Unit(benchmark::kMillisecond)->Iterations(3);

/// The sampling-based alternative on the same static configurations: a flood fill of
/// (x, y, theta) cells at 2e-3 of the diameter and 900 orientations.
static void BM_CompleteFloodFillOracle(benchmark::State& state) {
  const auto& pool = loosened();
  size_t i = 0;
  for (auto _ : state) {
    Scene s = pool[i++ % 4];
    const CompleteSlices sl(s);
    OffsetFit f;
    if (sl.jam_margin(s.object_pose.theta, &f) > 0) s.object_pose = sl.scene_pose(rotate(s.object_pose.theta, f.u), s.object_pose.theta);
    const double d = diameter(s.polygon);
    benchmark::DoNotOptimize(ics::oracle::flood_cage(s, 2e-3 * d, 900, 1.5 * d + 1.0, 4000000).cells);
  }
}
BENCHMARK(BM_CompleteFloodFillOracle)->Unit(benchmark::kMillisecond)->Iterations(4);

static void BM_EscapePath(benchmark::State& state) {
  static const std::vector<Scene> pool = [] {
    std::vector<Scene> out;
    for (const Instance& in : instances()) {
      const CompleteMaxIcs m = max_ics_complete(in.scene, in.k, in.dir);
      if (m.status != MaxIcsStatus::Ok || out.size() >= 8) continue;
      Scene s = in.scene;
      s.discs[in.k] += 1.05 * m.max_ics * in.dir.normalized();
      if (escape_path(s).status == EscapeStatus::Found) out.push_back(s);
    }
    return out;
  }();
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(escape_path(pool[i++ % pool.size()]).path.size());
}
BENCHMARK(BM_EscapePath)->Unit(benchmark::kMillisecond);

/// One jam margin (the offset fit of the three discs) on the loosened grasps, at orientations
/// 1e-3 rad apart: cold (no hint: the local searches from the discs' mean) and warm (the previous
/// orientation's basis, as the walks and golden sections do).
static void BM_JamMarginFit(benchmark::State& state) {
  const bool warm = state.range(0) == 1;
  const auto& pool = loosened();
  std::vector<CompleteSlices> slices;
  for (const Scene& s : pool) slices.emplace_back(s);
  size_t i = 0;
  int step = 0;
  FitHint hint;
  for (auto _ : state) {
    const CompleteSlices& sl = slices[i % slices.size()];
    const double theta = pool[i % pool.size()].object_pose.theta + 1e-3 * step;
    benchmark::DoNotOptimize(sl.jam_margin(theta, nullptr, warm ? &hint : nullptr));
    if (++step == 200) step = 0, ++i, hint = FitHint{};  // the next grasp starts cold
  }
}
BENCHMARK(BM_JamMarginFit)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
