// Exact certification speed against floating point: the demo plan, one caged step, MaxICS.
#include <benchmark/benchmark.h>

#include "ics/certify/certify.hpp"
#include "ics/kernel/max_ics.hpp"
#include "ics/planner/manipulation.hpp"
#include "oracle.hpp"

#include <random>
#include <stdexcept>

using namespace ics;

namespace {
/// The demo plan as written (r = 0.05, direct method), re-read from its JSON text.
const io::PlanSpec& demo_plan() {
  static const io::PlanSpec p = [] {
    const planner::PlanResult r = planner::plan_manipulation(planner::paper_demo_scene(0.05), planner::paper_demo_goal(), {});
    return io::parse_plan(io::parse_json(io::plan_to_json(planner::to_plan_spec(r.plan))));
  }();
  return p;
}

/// A one-step plan: the first move of the demo's first translation cycle, from the configuration
/// it starts in (a generic caged step).
const io::PlanSpec& one_step_plan(size_t* index_out = nullptr) {
  static size_t index = 0;
  static const io::PlanSpec p = [] {
    const io::PlanSpec& d = demo_plan();
    io::PlanSpec one = d;
    for (size_t i = 0; i < d.steps.size(); ++i)
      if (d.steps[i].label.rfind("translate: ", 0) == 0) {
        index = i;
        break;
      }
    if (index == 0) throw std::logic_error("the demo plan has no translation cycle");
    for (size_t i = 0; i < index; ++i) (*one.scene.discs)[d.steps[i].disc] = d.steps[i].to;
    one.scene.object_pose = *d.steps[index - 1].object_pose;
    one.steps = {d.steps[index]};
    return one;
  }();
  if (index_out) *index_out = index;
  return p;
}
}  // namespace

/// A long plan: the demo scene carried 400 diameters and turned 40 rad (3114 moves).
const io::PlanSpec& long_plan() {
  static const io::PlanSpec p = [] {
    const planner::PlanResult r = planner::plan_manipulation(planner::paper_demo_scene(0.05), {400, 0, 40}, {});
    if (r.status != planner::Status::Solved) throw std::logic_error("the long plan did not solve");
    return io::parse_plan(io::parse_json(io::plan_to_json(planner::to_plan_spec(r.plan))));
  }();
  return p;
}

certify::CertifyOptions path_options(bool exact_only) {
  certify::CertifyOptions o;
  o.exact_only = exact_only;
  return o;
}

/// Arg 0: the interval filter first (the default); arg 1: --exact-only.
static void BM_CertifyDemoPlan(benchmark::State& state) {
  const io::PlanSpec& p = demo_plan();
  const certify::CertifyOptions o = path_options(state.range(0) == 1);
  certify::Report r;
  for (auto _ : state) benchmark::DoNotOptimize((r = certify::certify_plan(p, o)).verdict);
  state.counters["steps"] = static_cast<double>(p.steps.size());
  state.counters["filtered"] = r.filtered_steps;
  state.SetLabel(state.range(0) == 1 ? "exact-only" : "filtered");
}
BENCHMARK(BM_CertifyDemoPlan)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

static void BM_CertifyOneStep(benchmark::State& state) {
  const io::PlanSpec& p = one_step_plan();
  const certify::CertifyOptions o = path_options(state.range(0) == 1);
  for (auto _ : state) benchmark::DoNotOptimize(certify::certify_plan(p, o).verdict);
  state.SetLabel(state.range(0) == 1 ? "exact-only" : "filtered");
}
BENCHMARK(BM_CertifyOneStep)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

/// The cost of one more caged step in a plan: the long plan's time over its steps (the start
/// and the frame are paid once).
static void BM_CertifyLongPlan(benchmark::State& state) {
  const io::PlanSpec& p = long_plan();
  const certify::CertifyOptions o = path_options(state.range(0) == 1);
  certify::Report r;
  for (auto _ : state) benchmark::DoNotOptimize((r = certify::certify_plan(p, o)).verdict);
  state.counters["steps"] = static_cast<double>(p.steps.size());
  state.counters["filtered"] = r.filtered_steps;
  state.counters["per_step"] = benchmark::Counter(static_cast<double>(p.steps.size()),
                                                  benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(state.range(0) == 1 ? "exact-only" : "filtered");
}
BENCHMARK(BM_CertifyLongPlan)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_CertifyLongPlan)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

static void BM_CheckOneStepFp(benchmark::State& state) {
  const io::PlanSpec& p = one_step_plan();
  const kernel::Scene s = io::to_kernel(p.scene);
  const auto frame = kernel::make_cage_frame(s);
  const kernel::Vec2 to(p.steps[0].to[0].value, p.steps[0].to[1].value);
  const int k = p.steps[0].disc;
  const double len = (to - s.discs[k]).norm();
  for (auto _ : state)
    benchmark::DoNotOptimize(kernel::max_ics(*frame, s.discs, s.object_pose.theta, k, (to - s.discs[k]) / len, 1e-9).max_ics >= len);
}
BENCHMARK(BM_CheckOneStepFp)->Unit(benchmark::kMicrosecond);

static void BM_MaxIcsExact30Digits(benchmark::State& state) {
  const io::PlanSpec& p = one_step_plan();
  for (auto _ : state)
    benchmark::DoNotOptimize(certify::exact_max_ics_towards(p.scene, p.steps[0].disc, p.steps[0].to, 30).value);
}
BENCHMARK(BM_MaxIcsExact30Digits)->Unit(benchmark::kMillisecond);

/// Exact MaxICS on generic scenes: random rational 3..8-gons (fixed seed) held by a loosened
/// immobilizing grasp, a disc opening at up to 0.5 rad off its normal. Arg 0: the filtered route
/// (intervals, then MPFI); arg 1: --exact-only (Sturm over CORE::Expr). Counter: how many of the
/// instances the filtered route decided.
static void BM_MaxIcsExactGeneric(benchmark::State& state) {
  struct Instance {
    io::SceneSpec spec;
    int k;
    io::Number dx, dy;
  };
  static const std::vector<Instance> instances = [] {
    std::vector<Instance> out;
    std::mt19937 rng(81);
    std::uniform_real_distribution<double> U(-1, 1);
    for (int t = 0; out.size() < 8 && t < 200; ++t) {
      kernel::Scene s;
      s.polygon = oracle::random_convex_polygon(rng, 3 + t % 6);
      s.object_pose = {0, 0, 0};
      if (!oracle::random_immobilizing_grasp(rng, s, 0.0)) continue;
      const int k = 1 + static_cast<int>(rng() % 2);
      s.discs[0] -= 1e-3 * kernel::inward_normal(s.polygon, s.contact_edges[0]);
      const kernel::Vec2 dir = kernel::rotate(0.5 * U(rng), -kernel::inward_normal(s.polygon, s.contact_edges[k]));
      const io::SceneSpec spec = io::from_kernel(s);
      if (kernel::max_ics(io::to_kernel(spec), k, dir).status != kernel::MaxIcsStatus::Ok) continue;
      out.push_back({spec, k, {io::format_double(dir.x()), dir.x()}, {io::format_double(dir.y()), dir.y()}});
    }
    return out;
  }();
  const bool exact_only = state.range(0) == 1;
  size_t i = state.range(1) < 0 ? 0 : static_cast<size_t>(state.range(1));
  const size_t stride = state.range(1) < 0 ? 1 : 0;
  int filtered = 0, n = 0;
  for (auto _ : state) {
    const Instance& in = instances[i % instances.size()];
    i += stride;
    const certify::ExactMaxIcs m = certify::exact_max_ics(in.spec, in.k, in.dx, in.dy, 30, exact_only);
    filtered += m.decided_by == certify::DecidedBy::Filter;
    ++n;
  }
  state.counters["filtered_share"] = n ? double(filtered) / n : 0.0;
  state.SetLabel(exact_only ? "exact-only" : "filtered");
}
BENCHMARK(BM_MaxIcsExactGeneric)->Args({0, -1})->Args({1, -1})->Unit(benchmark::kMillisecond);

static void BM_MaxIcsFpSameInstance(benchmark::State& state) {
  const io::PlanSpec& p = one_step_plan();
  const kernel::Scene s = io::to_kernel(p.scene);
  const int k = p.steps[0].disc;
  const kernel::Vec2 to(p.steps[0].to[0].value, p.steps[0].to[1].value);
  for (auto _ : state) benchmark::DoNotOptimize(kernel::max_ics(s, k, to - s.discs[k]).max_ics);
}
BENCHMARK(BM_MaxIcsFpSameInstance)->Unit(benchmark::kMicrosecond);

static void BM_PlanDemo(benchmark::State& state) {
  const kernel::Scene s = planner::paper_demo_scene(0);
  for (auto _ : state) benchmark::DoNotOptimize(planner::plan_manipulation(s, planner::paper_demo_goal(), {}).status);
}
BENCHMARK(BM_PlanDemo)->Unit(benchmark::kMillisecond);

/// Random 8-gons (fixed seeds), best grasp, home positions 2 out, random goal: one instance
/// per argument, so the report lists each (median and worst over the arguments).
static void BM_PlanRandom8gon(benchmark::State& state) {
  std::mt19937 rng(1000 + static_cast<unsigned>(state.range(0)));
  std::uniform_real_distribution<double> U(-1, 1);
  const auto poly = oracle::random_convex_polygon(rng, 8);
  const planner::GraspResult g = planner::select_grasps(poly, 0.02, 1, {});
  kernel::Scene s = planner::place_grasp(poly, 0.02, {0, 0, 0}, g.grasps[0]);
  for (int i = 0; i < 3; ++i) s.discs[i] -= 2.0 * kernel::inward_normal(poly, s.contact_edges[i]);
  const kernel::Pose goal{3 * U(rng), 3 * U(rng), 3 * U(rng)};
  const io::SceneSpec spec = io::from_kernel(s);
  auto n = [](double v) { return io::Number{io::format_double(v), v}; };
  const std::array<io::Number, 3> g3{n(goal.x), n(goal.y), n(goal.theta)};
  planner::PlanResult r;
  for (auto _ : state) r = planner::plan_scene(spec, g3, {});
  state.counters["solved"] = r.status == planner::Status::Solved ? 1 : 0;
  state.counters["moves"] = static_cast<double>(r.plan.steps.size());
  state.counters["lower_bound"] = r.lower_bound_moves;
  // Like `ics plan`, the plan counts only when the exact certifier certifies it as written
  // (outside the timed loop).
  if (r.status == planner::Status::Solved) {
    const io::PlanSpec written = io::parse_plan(io::parse_json(io::plan_to_json(planner::to_plan_spec(r, spec))));
    const bool certified = certify::certify_plan(written).verdict == certify::Verdict::Certified;
    state.counters["certified"] = certified ? 1 : 0;
    if (!certified) state.SkipWithError("the plan is not certified exactly");
  }
}
BENCHMARK(BM_PlanRandom8gon)->DenseRange(0, 11)->Unit(benchmark::kMillisecond);
