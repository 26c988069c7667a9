// `ics bench`: floating point against exact arithmetic (speed, agreement on random and
// near-degenerate families) and the analytic cage against OMPL's escape search, in one process.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <sstream>

#include "commands.hpp"
#include "ics/certify/certify.hpp"
#include "ics/io/error.hpp"
#include "ics/kernel/max_ics.hpp"
#include "ics/planner/manipulation.hpp"
#include "ompl_peer.hpp"
#include "ics/bench/families.hpp"
#include "ics/figures/bench_plots.hpp"

namespace ics::apps {
using namespace ics::figures;
using namespace ics::bench;
namespace k = ics::kernel;
namespace ce = ics::certify;
using json = nlohmann::ordered_json;

namespace {
constexpr double kPi = 3.14159265358979323846;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}
FilterTally* g_filter = nullptr;  ///< where exact_safe counts (set per section)
int g_filter_differs = 0;
json to_json(const FilterTally& t) {
  return {{"caged_steps", t.steps}, {"filtered", t.filtered}, {"fallbacks", t.fallbacks},
          {"fallback_rate", t.steps ? double(t.fallbacks) / t.steps : 0.0}, {"filtered_vs_exact_only_differs", t.differs}};
}
json to_json(const Tally& t) {
  return {{"instances", t.n}, {"fp_disagreements_with_tolerance", t.differs_tol},
          {"fp_disagreements_zero_tolerance", t.differs_zero}, {"fp_false_safe", t.false_safe},
          {"exact_wrong_by_construction", t.exact_wrong}};
}

/// exact_safe counted in the current section's tally, and in the run's total of disagreements.
bool counted_exact_safe(const io::PlanSpec& p) {
  const int before = g_filter ? g_filter->differs : 0;
  const bool r = exact_safe(p, g_filter);
  if (g_filter) g_filter_differs += g_filter->differs - before;
  return r;
}
void counted_family_a(const Instance& in, int kexp, Tally& tally) {
  const int before = g_filter ? g_filter->differs : 0;
  family_a(in, kexp, tally, g_filter);
  if (g_filter) g_filter_differs += g_filter->differs - before;
}

int run_bench(bool quick, bool as_json, const std::string& out_dir) {
  const auto t_start = Clock::now();
  std::mt19937 rng(20261212);
  std::vector<Instance> pool;
  while (pool.size() < (quick ? 60u : 300u)) {
    Instance in;
    if (random_instance(rng, 3 + static_cast<int>(pool.size() % 10), in)) pool.push_back(in);
  }
  json j;
  // 1. Speed.
  std::vector<double> fp_ns, exact_ms, fp_step_us, exact_step_ms, filtered_step_us;
  ce::CertifyOptions exact_only;
  exact_only.exact_only = true;
  for (size_t i = 0; i < pool.size(); ++i) {
    const Instance& in = pool[i];
    auto t = Clock::now();
    const int reps = 200;
    double sink = 0;
    for (int r = 0; r < reps; ++r) sink += k::max_ics(in.scene, in.k, in.dir).max_ics;
    fp_ns.push_back(1e9 * since(t) / reps);
    const double m = sink / reps;
    const io::PlanSpec p = one_step(in, point_of(in.scene.discs[in.k] + 0.5 * m * in.dir.normalized()));
    t = Clock::now();
    for (int r = 0; r < reps; ++r) sink += fp_safe(p, 1e-9);
    fp_step_us.push_back(1e6 * since(t) / reps);
    t = Clock::now();
    for (int r = 0; r < 20; ++r) (void)ce::certify_plan(p);
    filtered_step_us.push_back(1e6 * since(t) / 20);
    if (i < (quick ? 20u : 60u)) {
      t = Clock::now();
      (void)ce::certify_plan(p, exact_only);
      exact_step_ms.push_back(1e3 * since(t));
      t = Clock::now();
      (void)ce::exact_max_ics_towards(spec_of(in), in.k, point_of(in.scene.discs[in.k] + in.dir.normalized()), 30);
      exact_ms.push_back(1e3 * since(t));
    }
  }
  j["fp_maxics_ns_median"] = median(fp_ns);
  j["exact_maxics_ms_median"] = median(exact_ms);
  j["fp_step_us_median"] = median(fp_step_us);
  j["exact_step_ms_median"] = median(exact_step_ms);
  j["exact_over_fp_ratio"] = median(exact_step_ms) * 1e3 / median(fp_step_us);
  j["filtered_step_us_median"] = median(filtered_step_us);
  j["filtered_over_fp_ratio"] = median(filtered_step_us) / median(fp_step_us);
  // Growth with the polygon's size and with the number of plan steps.
  json growth = json::array();
  std::map<std::string, std::vector<std::pair<double, double>>> size_series;
  for (int n : {3, 4, 8, 16, 32, 64}) {
    std::vector<double> f, e;
    for (int c = 0; c < (quick ? 3 : 8);) {
      Instance in;
      if (!random_instance(rng, n, in)) continue;
      ++c;
      auto t = Clock::now();
      for (int r = 0; r < 100; ++r) (void)k::max_ics(in.scene, in.k, in.dir);
      f.push_back(1e9 * since(t) / 100);
      const double m = k::max_ics(in.scene, in.k, in.dir).max_ics;
      t = Clock::now();
      (void)ce::certify_plan(one_step(in, point_of(in.scene.discs[in.k] + 0.5 * m * in.dir.normalized())), exact_only);
      e.push_back(1e3 * since(t));
    }
    growth.push_back({{"vertices", n}, {"fp_maxics_ns", median(f)}, {"exact_step_ms", median(e)}});
    size_series["floating-point MaxICS"].push_back({double(n), median(f) / 1e3});
    size_series["exact step (exact-only)"].push_back({double(n), 1e3 * median(e)});
  }
  j["growth_with_vertices"] = growth;
  json steps_growth = json::array();
  {
    const planner::PlanResult pr = planner::plan_manipulation(planner::paper_demo_scene(0.05), planner::paper_demo_goal(), {});
    const io::PlanSpec full = io::parse_plan(io::parse_json(io::plan_to_json(planner::to_plan_spec(pr.plan))));
    for (size_t n : {5u, 10u, 20u, 37u}) {
      io::PlanSpec p = full;
      p.steps.resize(std::min(n, p.steps.size()));
      auto t = Clock::now();
      (void)ce::certify_plan(p, exact_only);
      const double exact = 1e3 * since(t);
      t = Clock::now();
      (void)ce::certify_plan(p);
      const double filtered = 1e3 * since(t);
      t = Clock::now();
      (void)fp_plan_verdict(p);
      steps_growth.push_back(
          {{"steps", p.steps.size()}, {"exact_ms", exact}, {"filtered_ms", filtered}, {"fp_ms", 1e3 * since(t)}});
    }
  }
  j["growth_with_steps"] = steps_growth;
  // 2. Agreement on random instances: steps ending within +-2% of the floating-point MaxICS.
  Tally random_tally;
  FilterTally random_filter;
  g_filter = &random_filter;
  const int random_n = quick ? 400 : 10000;
  std::uniform_real_distribution<double> E(-0.02, 0.02);
  for (int i = 0; i < random_n; ++i) {
    const Instance& in = pool[i % pool.size()];
    const double m = k::max_ics(in.scene, in.k, in.dir).max_ics;
    const io::PlanSpec p = one_step(in, point_of(in.scene.discs[in.k] + m * (1 + E(rng)) * in.dir.normalized()));
    random_tally.add(counted_exact_safe(p), fp_safe(p, k::kDefaultOverlapTolerance), fp_safe(p, 0.0));
  }
  j["instances"] = random_tally.n;
  j["random"] = to_json(random_tally);
  j["random"]["filter"] = to_json(random_filter);
  // Near-degenerate families, for k = 3 .. 20.
  json families = json::object();
  std::map<std::string, std::vector<std::pair<double, double>>> rate_series;
  const int per_k = quick ? 2 : 8;
  // step_exp > 0: the step ends at MaxICS (1 +- 10^-step_exp) whatever k is (the geometry
  // carries the degeneracy); 0: at MaxICS (1 +- 10^-k).
  auto run_family = [&](const std::string& name, const std::function<Instance(const Instance&, int)>& make,
                        int step_exp, int copies) {
    json rows = json::array();
    for (int kexp = 3; kexp <= 20; kexp += quick ? 3 : 1) {
      Tally t;
      FilterTally ft;
      g_filter = &ft;
      int skipped = 0;
      std::string why;
      for (int c = 0; c < copies; ++c) {
        try {
          counted_family_a(make(pool[(c * 7 + kexp) % pool.size()], kexp), step_exp > 0 ? step_exp : kexp, t);
        } catch (const io::InputError& e) {
          ++skipped;  // the exact MaxICS is undefined there (reported, not hidden)
          why = e.what();
        }
      }
      json row = to_json(t);
      row["filter"] = to_json(ft);
      if (skipped) row["skipped"] = skipped, row["skip_reason"] = why;
      row["k"] = kexp;
      rows.push_back(row);
      rate_series[name].push_back({double(kexp), t.n ? double(t.differs_tol) / t.n : 0.0});
    }
    families[name] = rows;
  };
  run_family("a: MaxICS x (1 +- 10^-k)", [](const Instance& in, int) { return in; }, 0, per_k);
  run_family("b: contact 4 10^-k from an edge end", [](const Instance&, int kexp) { return contact_near_end(kexp); }, 3, 1);
  run_family("c: edges 2 10^-k from anti-parallel", [](const Instance&, int kexp) { return near_parallel(kexp); }, 3, 1);
  run_family("d: critical curve 10^-k from tangent to the contact curve", [](const Instance&, int kexp) { return near_tangent(kexp); }, 3, 1);
  run_family("e1: shifted by 1e6", [](const Instance& in, int) { return transformed(in, 1.0, 1e6); }, 0, per_k);
  run_family("e2: scaled by 1e-6", [](const Instance& in, int) { return transformed(in, 1e-6, 0.0); }, 0, per_k);
  j["families"] = families;
  j["families_not_built"] = json::array();
  int disagreements = random_tally.differs_tol, false_safe = random_tally.false_safe;
  for (const auto& [name, rows] : families.items())
    for (const auto& r : rows) {
      disagreements += r["fp_disagreements_with_tolerance"].get<int>();
      false_safe += r["fp_false_safe"].get<int>();
    }
  g_filter = nullptr;
  j["fp_disagreements"] = disagreements;
  j["filter_disagreements"] = g_filter_differs;
  j["fp_false_safe"] = false_safe;
  // 3. Peer: OMPL escape search on the paper's grasp (r = 0.02) opened along each disc's normal.
  ompl_seed(7);
  std::vector<double> decide_ms, rel_err, estimate_s;
  const double limit = quick ? 0.1 : 0.5;
  for (int d = 0; d < (quick ? 1 : 3); ++d) {
    k::Scene base = k::paper_triangle_scene(0.02);
    // Loosened by 1e-9 so that the written decimals are exactly caged (not overlapping by 1e-17).
    for (int i = 0; i < 3; ++i) base.discs[i] -= 1e-9 * k::inward_normal(base.polygon, i);
    base = io::to_kernel(io::from_kernel(base));
    const k::Vec2 out = -k::inward_normal(base.polygon, d);
    const io::SceneSpec spec = io::from_kernel(base);
    const double exact = std::stod(ce::exact_max_ics(spec, d, num(out.x()), num(out.y()), 20).value);
    auto opened = [&](double delta) {
      k::Scene s = base;
      s.discs[d] += delta * out;
      return s;
    };
    for (double f : {0.7, 1.3}) decide_ms.push_back(1e3 * ompl_escape(opened(f * exact), limit).seconds);
    const auto t = Clock::now();
    double lo = 0.0, hi = 2.0 * exact;
    for (int it = 0; it < (quick ? 5 : 8); ++it) {
      const double mid = 0.5 * (lo + hi);
      (ompl_escape(opened(mid), limit).escaped ? hi : lo) = mid;
    }
    estimate_s.push_back(since(t));
    rel_err.push_back(std::abs(0.5 * (lo + hi) - exact) / exact);
  }
  j["peer"] = {{"ompl_decide_ms_median", median(decide_ms)},
               {"ompl_maxics_rel_error_median", median(rel_err)},
               {"ompl_maxics_seconds_median", median(estimate_s)},
               {"time_limit_s", limit},
               {"planner", "RRTConnect in SE(2), OMPL 1.5"},
               {"decide_over_fp_maxics_ratio", median(decide_ms) * 1e6 / median(fp_ns)}};
  j["seconds"] = since(t_start);
  j["quick"] = quick;
  if (!out_dir.empty()) {
    Outputs files(true, {});  // checked with the user's --force before the run
    files.add(out_dir + "/time-vs-vertices.svg",
              plot_svg("Time against polygon size", "vertices", "time (us)", size_series, true));
    files.add(out_dir + "/disagreement-vs-k.svg",
              small_multiples_svg("Floating point (tolerance 1e-9) disagreeing with exact: one panel per family",
                                  "k (step or geometry 10^-k from the event)", "rate", rate_series));
    std::ostringstream md;
    md << "# ics bench results\n\n" << (quick ? "Quick run" : "Full run") << ", " << j["seconds"].get<double>()
       << " s.\n\n| quantity | median |\n|---|---|\n"
       << "| floating-point MaxICS | " << j["fp_maxics_ns_median"].get<double>() << " ns |\n"
       << "| exact MaxICS, 30 digits | " << j["exact_maxics_ms_median"].get<double>() << " ms |\n"
       << "| floating-point step check | " << j["fp_step_us_median"].get<double>() << " us |\n"
       << "| exact step certification | " << j["exact_step_ms_median"].get<double>() << " ms |\n"
       << "| exact / fp (step) | " << j["exact_over_fp_ratio"].get<double>() << " |\n"
       << "| filtered step certification | " << j["filtered_step_us_median"].get<double>() << " us |\n"
       << "| filtered / fp (step) | " << j["filtered_over_fp_ratio"].get<double>() << " |\n"
       << "| OMPL decide one configuration | " << j["peer"]["ompl_decide_ms_median"].get<double>() << " ms |\n"
       << "| OMPL MaxICS by bisection: relative error | " << j["peer"]["ompl_maxics_rel_error_median"].get<double>() << " |\n\n"
       << "Random steps within 2% of MaxICS: " << random_tally.n << " instances, " << random_tally.differs_tol
       << " disagreements (tolerance 1e-9), " << random_tally.differs_zero << " (zero tolerance), "
       << random_tally.false_safe << " called safe by floating point but refuted exactly; the interval filter "
       << "decided " << random_filter.filtered << " of " << random_filter.steps << " caged steps ("
       << random_filter.fallbacks << " fallbacks to the exact path).\n\n"
       << "| family | k | instances | fp differs (tol) | fp differs (0) | fp false safe | exact wrong | filter fallbacks |\n"
       << "|---|---|---|---|---|---|---|---|\n";
    for (const auto& [name, rows] : families.items())
      for (const auto& r : rows)
        md << "| " << name << " | " << r["k"] << " | " << r["instances"] << " | " << r["fp_disagreements_with_tolerance"]
           << " | " << r["fp_disagreements_zero_tolerance"] << " | " << r["fp_false_safe"] << " | "
           << r["exact_wrong_by_construction"] << " | " << r["filter"]["fallbacks"] << " of "
           << r["filter"]["caged_steps"] << " |\n";
    md << "\n![time](time-vs-vertices.svg)\n\n![disagreement](disagreement-vs-k.svg)\n";
    files.add(out_dir + "/benchmarks.md", md.str());
    files.add(out_dir + "/bench.json", j.dump(2) + "\n");
    files.write();
  }
  if (as_json) {
    print_json(j);
  } else {
    std::printf("fp MaxICS %.0f ns, exact MaxICS %.2f ms, fp step %.2f us, exact step %.2f ms (ratio %.0f)\n",
                j["fp_maxics_ns_median"].get<double>(), j["exact_maxics_ms_median"].get<double>(),
                j["fp_step_us_median"].get<double>(), j["exact_step_ms_median"].get<double>(),
                j["exact_over_fp_ratio"].get<double>());
    std::printf("agreement: %d random instances; %d fp disagreements in all, %d fp false safe\n", random_tally.n,
                disagreements, false_safe);
    std::printf("peer (OMPL RRTConnect): decide %.1f ms, MaxICS relative error %.3g\n",
                j["peer"]["ompl_decide_ms_median"].get<double>(), j["peer"]["ompl_maxics_rel_error_median"].get<double>());
    std::printf("filter: step %.1f us (%.1f x fp); random steps: %d fallbacks of %d caged steps\n",
                j["filtered_step_us_median"].get<double>(), j["filtered_over_fp_ratio"].get<double>(),
                random_filter.fallbacks, random_filter.steps);
  }
  if (g_filter_differs > 0) {
    std::fprintf(stderr, "ics: internal error: the filtered certifier and --exact-only differ on %d instance(s)\n",
                 g_filter_differs);
    return 4;
  }
  return 0;
}
}  // namespace

void add_bench_command(CLI::App& app, std::function<int()>& action) {
  struct Opts {
    bool quick = false, json = false, force = false;
    std::string out;
  };
  auto o = std::make_shared<Opts>();
  auto* b = app.add_subcommand("bench", "floating point against exact, and the analytic cage against OMPL escape search");
  b->add_flag("--quick", o->quick, "a shorter run (under a minute)");
  b->add_flag("--json", o->json, "print one JSON object");
  b->add_option("--out", o->out, "write benchmarks.md, bench.json and SVG plots into this folder");
  b->add_flag("--force", o->force, "replace those files when they exist");
  b->callback([o, &action] {
    action = [o] {
      if (!o->out.empty()) {  // before the run, not after it
        Outputs files(o->force, {});
        for (const char* f : {"/time-vs-vertices.svg", "/disagreement-vs-k.svg", "/benchmarks.md", "/bench.json"})
          files.add(o->out + f, "");
        files.check();
      }
      return run_bench(o->quick, o->json, o->out);
    };
  });
}

}  // namespace ics::apps
