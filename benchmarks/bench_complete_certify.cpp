// The complete criterion's certifier: box certificates against the paper's exact certifier on the
// same plans, the rigorous bracket of the complete MaxICS against the exact ICS MaxICS.
#include <benchmark/benchmark.h>

#include <optional>
#include <string>

#include "../certify/src/squeeze_check.hpp"
#include "ics/certify/certify.hpp"
#include "ics/kernel/complete.hpp"
#include "ics/io/plan_io.hpp"
#include "ics/planner/manipulation.hpp"
#include "one_step.hpp"
#include "reference_scenes.hpp"

using namespace ics;

namespace {
/// The paper's demo plan (r = 0), as a plan file reads it.
const io::PlanSpec& demo_plan() {
  static const io::PlanSpec p = [] {
    const planner::PlanResult pr = planner::plan_manipulation(planner::paper_demo_scene(0), planner::paper_demo_goal(), {});
    return io::parse_plan(io::parse_json(io::plan_to_json(planner::to_plan_spec(pr.plan))));
  }();
  return p;
}
/// The unit triangle, midpoint contacts, r = 1/10, disc 1 along (0, 1) by `t` (COMPLETE.md: ICS
/// 0.37564, complete 0.42848).
io::PlanSpec triangle_step(double t) {
  return oracle::one_step_plan(io::from_kernel(oracle::midpoint_triangle(0.1)), 1, kernel::Vec2(0, 1), t);
}
certify::CertifyOptions boxes_only() {
  certify::CertifyOptions o;
  o.criterion = kernel::Criterion::Complete;
  o.ics_first = false;
  o.escape_paths = false;
  return o;
}
}  // namespace

static void BM_CertifyIcsDemoPlan(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(certify::certify_plan(demo_plan()).verdict);
  state.counters["steps"] = static_cast<double>(demo_plan().steps.size());
}
BENCHMARK(BM_CertifyIcsDemoPlan)->Unit(benchmark::kMillisecond);

/// Arg 1: with the floating-point walk of every reachable part beside the proof (the default), 0: the proof alone.
static void BM_CertifyCompleteBoxesDemoPlan(benchmark::State& state) {
  certify::CertifyOptions o = boxes_only();
  o.walk_every_part = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(certify::certify_plan(demo_plan(), o).verdict);
  state.counters["steps"] = static_cast<double>(demo_plan().steps.size());
}
BENCHMARK(BM_CertifyCompleteBoxesDemoPlan)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

static void BM_CertifyCompleteBoxesPastIcs(benchmark::State& state) {
  const io::PlanSpec p = triangle_step(0.40);  // past the paper's MaxICS, inside the complete one
  const certify::CertifyOptions o = boxes_only();
  for (auto _ : state) benchmark::DoNotOptimize(certify::certify_plan(p, o).verdict);
}
BENCHMARK(BM_CertifyCompleteBoxesPastIcs)->Unit(benchmark::kMillisecond);

static void BM_CertifyCompleteRefuteEscape(benchmark::State& state) {
  const io::PlanSpec p = triangle_step(0.50);  // past the complete MaxICS: a proven escape
  const certify::CertifyOptions o = boxes_only();
  for (auto _ : state) benchmark::DoNotOptimize(certify::certify_plan(p, o).verdict);
}
BENCHMARK(BM_CertifyCompleteRefuteEscape)->Unit(benchmark::kMillisecond);

static void BM_ExactIcsMaxIcsTriangle(benchmark::State& state) {
  const io::SceneSpec s = io::from_kernel(oracle::midpoint_triangle(0.1));
  for (auto _ : state) benchmark::DoNotOptimize(certify::exact_max_ics(s, 1, {"0", 0.0}, {"1", 1.0}, 30).value);
}
BENCHMARK(BM_ExactIcsMaxIcsTriangle)->Unit(benchmark::kMillisecond);

static void BM_ExactCompleteMaxIcsTriangle(benchmark::State& state) {
  const io::SceneSpec s = io::from_kernel(oracle::midpoint_triangle(0.1));
  std::string value;
  for (auto _ : state) value = certify::exact_complete_max_ics(s, 1, {"0", 0.0}, {"1", 1.0}).value;
  state.counters["digits"] = static_cast<double>(value.size() - 2);
}
BENCHMARK(BM_ExactCompleteMaxIcsTriangle)->Unit(benchmark::kMillisecond);

/// The loose pentagon (r = 1/10, rational discs): disc 0 along (1, -2), a pair parting across the
/// width (the root of a quadratic, 30 digits), and along (-1, 2), a closing move ending by a
/// squeeze (box certificates only: a bracket about 1e-3 wide).
static void BM_ExactCompleteMaxIcsPentagon(benchmark::State& state) {
  static const io::PlanSpec p =
      io::load_plan(std::string(ICS_TEST_CASES) + "/pentagon-complete-plan-pair-touches-across-width.json");
  const bool width = state.range(0) != 0;
  const io::Number dx{width ? "1" : "-1", width ? 1.0 : -1.0}, dy{width ? "-2" : "2", width ? -2.0 : 2.0};
  std::string value;
  for (auto _ : state) value = certify::exact_complete_max_ics(p.scene, 0, dx, dy, 30).value;
  state.counters["digits"] = static_cast<double>(value.size() - 2);
}
BENCHMARK(BM_ExactCompleteMaxIcsPentagon)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

namespace {
/// A 57-move complete plan of a random scene (tests/certify/cases), certified, as a plan file reads
/// it. (It was the heptagon's 68-move plan until the kernel's walk found that one squeezing a part
/// of the hole split off in its step 14: its certification now stops there.)
const io::PlanSpec& long_plan() {
  static const io::PlanSpec p = io::load_plan(std::string(ICS_TEST_CASES) + "/random-complete-plan-r4.json");
  return p;
}
}  // namespace

// The whole complete certification of a planner's plan (the paper's certifier first, then boxes).
static void BM_CertifyCompleteRandomPlan57(benchmark::State& state) {
  certify::CertifyOptions o;
  o.walk_every_part = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(certify::certify_plan(long_plan(), o).verdict);
  state.counters["steps"] = static_cast<double>(long_plan().steps.size());
}
BENCHMARK(BM_CertifyCompleteRandomPlan57)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(3);

// Its part that is floating point: the kernel's walk of every reachable part through each caged
// step (squeeze_check.hpp), here on the file's coordinates (the certifier uses its local frame).
static void BM_SqueezeCheckRandomPlan57(benchmark::State& state) {
  const io::PlanSpec& p = long_plan();
  for (auto _ : state) {
    kernel::Scene s = io::to_kernel(p.scene);
    std::optional<kernel::ReachableSet> reach;
    bool started = false;
    int squeezed = 0;
    for (const io::StepSpec& st : p.steps) {
      kernel::Scene after = s;
      after.discs[st.disc] = {st.to[0].value, st.to[1].value};
      if (!st.approach) {
        if (!started) reach = certify::complete::start_reach(kernel::caged(s), s.object_pose.theta), started = true;
        squeezed += certify::complete::check_reachable_parts(s, after, st.disc, s.object_pose.theta, reach).squeezed;
      }
      s = after;
    }
    benchmark::DoNotOptimize(squeezed);
  }
}
BENCHMARK(BM_SqueezeCheckRandomPlan57)->Unit(benchmark::kMillisecond)->Iterations(3);
