// `ics grasp`, `ics plan` and `ics demo`: thin layers over the planner.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "ics/certify/certify.hpp"
#include "ics/io/error.hpp"
#include "ics/io/plan_io.hpp"
#include "ics/io/scene_io.hpp"
#include "ics/pipeline/certified_plan.hpp"
#include "ics/planner/manipulation.hpp"
#include "ics/view/viewer.hpp"
#include "ics/figures/plan_pictures.hpp"

namespace ics::apps {
using namespace ics::figures;
namespace k = ics::kernel;
namespace pl = ics::planner;
using json = nlohmann::ordered_json;

/// A progress line on stderr at most twice a second, only when stderr is a terminal.
std::function<void(const std::string&)> terminal_progress() {
  if (!isatty(2)) return {};
  auto last = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  return [last](const std::string& line) {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::milliseconds(500)) return;
    *last = now;
    std::fprintf(stderr, "\r%-78.78s", line.c_str());
    std::fflush(stderr);
  };
}

namespace {

constexpr double kPi = 3.14159265358979323846;

pl::Method parse_method(const std::string& m) {
  if (m == "paper") return pl::Method::Paper;
  if (m == "direct") return pl::Method::Direct;
  throw UsageError("--method: expected paper or direct, got \"" + m + "\"");
}

/// A planner failure as the one-line error of every command: invalid input names its field (the
/// planner's messages are "field: message"), the other outcomes say what they are.
[[noreturn]] void planner_failure(pl::Status status, const std::string& message) {
  if (status == pl::Status::InvalidInput) {
    const size_t colon = message.find(": ");
    if (colon != std::string::npos && message.find(' ') > colon)
      throw io::InputError(message.substr(0, colon), message.substr(colon + 2));
    throw io::InputError("", message);
  }
  throw UsageError(std::string(pl::to_string(status)) + ": " + message);
}

void require_solved(const pl::PlanResult& r) {
  if (r.status != pl::Status::Solved) planner_failure(r.status, r.message);
}

json plan_summary(const pl::PlanResult& r, pl::Method m, double seconds) {
  return json{{"method", pl::to_string(m)},
              {"criterion", k::to_string(r.criterion)},
              {"max_translation_step", r.max_translation_step},
              {"max_rotation_step_deg", r.max_rotation_step * 180 / kPi},
              {"steps", r.plan.steps.size()},
              {"rotation_cycles", r.rotation_cycles},
              {"translation_cycles", r.translation_cycles},
              {"lower_bound_moves", r.lower_bound_moves},
              {"lower_bound_translation_per_cycle", r.lower_bound_translation},
              {"lower_bound_rotation_per_cycle_deg", r.lower_bound_rotation * 180 / kPi},
              {"path_length", r.path_length},
              {"straight_distance", r.straight_distance},
              {"path_deviation", r.path_deviation},
              {"plan_seconds", seconds}};
}

/// Index range [first, last] of the first cycle whose labels start with `prefix`: up to its
/// closing move, and the contact corrections that follow it (the paper's rotation cycle).
std::pair<int, int> first_cycle(const pl::Plan& p, const std::string& prefix) {
  const int n = static_cast<int>(p.steps.size());
  for (int i = 0; i < n; ++i) {
    if (p.steps[i].label.rfind(prefix, 0) != 0) continue;
    int last = i;
    while (last < n - 1 && p.steps[last].label.find(" close ") == std::string::npos &&
           p.steps[last].label.find(" push ") == std::string::npos)
      ++last;
    while (last + 1 < n && p.steps[last + 1].label.rfind("rotate: correct", 0) == 0) ++last;
    return {i, last};
  }
  return {-1, -1};
}

/// The plan in world doubles (as written), for pictures.
pl::PlanResult in_world(const pl::PlanResult& local, const io::PlanSpec& written) {
  pl::PlanResult r = local;
  r.plan.start = io::to_kernel(written.scene);
  for (size_t i = 0; i < r.plan.steps.size() && i < written.steps.size(); ++i) {
    const io::StepSpec& w = written.steps[i];
    r.plan.steps[i].to = k::Vec2(w.to[0].value, w.to[1].value);
    if (w.object_pose) r.plan.steps[i].object_pose = {(*w.object_pose)[0].value, (*w.object_pose)[1].value, (*w.object_pose)[2].value};
  }
  return r;
}

/// Queues the plan's pictures (Figs. 8 and 9) and its viewer in folder `dir` (the viewer's steps
/// coloured by `report` when the plan was certified).
void add_pictures(Outputs& out, const pl::PlanResult& local, const io::PlanSpec& written, const std::string& dir,
                  const std::string& title, const certify::Report* report) {
  const pl::PlanResult r = in_world(local, written);
  out.add(dir + "/configurations.svg", plan_snapshots_svg(r, title + ": immobilized configurations (Fig. 8)"));
  const auto tr = first_cycle(r.plan, "translate");
  if (tr.first >= 0)
    out.add(dir + "/translation-cycle.svg", plan_stages_svg(r.plan, tr.first, tr.second, "One translation cycle (Fig. 9 b-d)"));
  const auto rot = first_cycle(r.plan, "rotate");
  if (rot.first >= 0)
    out.add(dir + "/rotation-cycle.svg", plan_stages_svg(r.plan, rot.first, rot.second, "One rotation cycle (Fig. 9 e-i)"));
  out.add(dir + "/viewer.html",
          view::plan_viewer_html(written, report ? std::optional<view::VerdictInfo>(view::verdict_info(*report)) : std::nullopt,
                                 title));
}

/// The app's progress line around the pipeline's certification of a plan as written.
std::function<void(size_t, size_t)> certify_progress() {
  const auto progress = terminal_progress();
  if (!progress) return {};
  return [progress](size_t done, size_t total) {
    progress("certifying: step " + std::to_string(done) + " of " + std::to_string(total));
  };
}

/// One plan through the pipeline (planned, written, certified as written), its lines cleared.
pipeline::CertifiedPlan run_pipeline(const io::SceneSpec& s, const std::array<io::Number, 3>& goal,
                                     const pl::Options& o, bool check, bool fall_back) {
  pipeline::PipelineOptions po;
  po.certify = check;
  po.fall_back = fall_back;
  po.certify_progress = certify_progress();
  pipeline::CertifiedPlan c = pipeline::plan_certified(s, goal, o, po);
  if (o.progress || po.certify_progress) std::fprintf(stderr, "\r%78s\r", "");
  return c;
}

constexpr int kNotCertifiedStatus = 5;

int run_grasp(const std::string& path, int top, bool as_json) {
  const io::SceneSpec spec = io::load_scene(path, false);
  std::vector<k::Vec2> poly;
  for (const auto& p : spec.polygon) poly.emplace_back(p[0].value, p[1].value);
  if (top < 1) throw UsageError("--top: must be at least 1");
  const pl::GraspResult g = pl::select_grasps(poly, spec.disc_radius.value, top, pl::Options{});
  if (g.status != pl::Status::Solved) planner_failure(g.status, g.message);
  if (as_json) {
    json arr = json::array();
    for (const auto& x : g.grasps)
      arr.push_back({{"edges", x.edges},
                     {"at", x.at},
                     {"centre", {x.centre.x(), x.centre.y()}},
                     {"end_margin", x.end_margin},
                     {"translation_step", x.translation_step},
                     {"min_translation_step", x.rank_value}});
    print_json(json{{"grasps", arr}});
    return 0;
  }
  std::printf("%-4s %-12s %-30s %-11s %s\n", "rank", "edges", "contact fractions", "end margin",
              "translation per cycle (min; per contact normal)");
  int rank = 1;
  for (const auto& x : g.grasps)
    std::printf("%-4d %-12s %-30s %-11.6g %.6g; %.6g %.6g %.6g\n", rank++,
                (std::to_string(x.edges[0]) + "," + std::to_string(x.edges[1]) + "," + std::to_string(x.edges[2])).c_str(),
                (std::to_string(x.at[0]).substr(0, 8) + " " + std::to_string(x.at[1]).substr(0, 8) + " " +
                 std::to_string(x.at[2]).substr(0, 8)).c_str(),
                x.end_margin, x.rank_value, x.translation_step[0], x.translation_step[1], x.translation_step[2]);
  return 0;
}

int run_plan(const std::string& path, const std::string& goal_text, const std::string& out, const std::string& svg_dir,
             const std::string& method, bool force, bool as_json, bool check, int max_moves, double slack,
             const std::string& criterion) {
  const io::SceneSpec spec = io::load_scene(path);
  const auto g = parse_numbers(goal_text, 3, "--goal");
  if (max_moves < 1) throw UsageError("--max-moves: must be at least 1");
  if (!(slack >= 0 && slack < 1e-3)) throw UsageError("--slack: must be a number in [0, 1e-3)");
  pl::Options o;
  o.method = parse_method(method);
  o.criterion = criterion == "complete" ? k::Criterion::Complete : k::Criterion::Ics;
  if (o.criterion == k::Criterion::Complete && o.method != pl::Method::Direct)
    throw UsageError("--criterion complete: plans with --method direct only (the paper's method is built on the ICS)");
  o.max_moves = max_moves;
  o.slack = slack;
  o.progress = terminal_progress();
  pipeline::CertifiedPlan c = run_pipeline(spec, {g[0], g[1], g[2]}, o, check, true);
  // Under the complete criterion, a plan not planned or not certified is replaced by the paper's
  // criterion's (said on standard error and in the JSON); nothing uncertified is written.
  if (c.fallback_from)
    std::fprintf(stderr, "ics: %s; the paper's criterion's plan is written instead (%zu moves%s)\n",
                 c.fallback_from->reason.c_str(), c.result.plan.steps.size(),
                 c.fallback_from->moves ? (" against " + std::to_string(c.fallback_from->moves)).c_str() : "");
  require_solved(c.result);
  const pl::PlanResult& r = c.result;
  const pipeline::WrittenPlan& w = c.written;
  const double seconds = c.plan_seconds;
  json j = plan_summary(r, o.method, seconds);
  if (c.fallback_from)
    j["fallback_from"] = {{"criterion", "complete"}, {"moves", c.fallback_from->moves}, {"reason", c.fallback_from->reason}};
  j["plan"] = out;
  j["exact_verdict"] = check ? json(certify::to_string(w.report.verdict)) : json("not checked");
  if (check) j["certify_seconds"] = w.certify_seconds;
  if (r.captured)
    j["capture"] = {{"closing_disc", r.capture.closing_disc},
                    {"opening", r.capture.opening},
                    {"orientation_tolerance", {r.capture.theta_lo, r.capture.theta_hi}},
                    {"position_margin", r.capture.position_margin}};
  if (check && w.report.verdict != certify::Verdict::Certified) {
    // Not a success: nothing is written, and the exit status says so.
    if (as_json) {
      j["error"] = {{"field", "plan"}, {"message", w.reason}};
      print_json(j);
    }
    std::fprintf(stderr, "ics: %s; no plan written\n",
                 w.reason.c_str());
    return kNotCertifiedStatus;
  }
  if (out == "-" && as_json) throw UsageError("-o: the plan and the --json report cannot both go to standard output");
  Outputs files(force, {path});
  files.add(out, w.text);
  if (!svg_dir.empty())
    add_pictures(files, r, io::parse_plan(io::parse_json(w.text)), svg_dir, path, check ? &w.report : nullptr);
  files.write();
  if (out == "-") {
    // The plan is on standard output: the summary goes to standard error.
    std::fprintf(stderr, "ics: planned %zu moves (lower bound %lld), certified exactly in %.0f ms\n", r.plan.steps.size(),
                 r.lower_bound_moves, 1e3 * w.certify_seconds);
    return 0;
  }
  if (as_json) {
    print_json(j);
  } else {
    std::printf("wrote %s: %zu moves (%d rotation cycles, %d translation cycles), planned in %.2f ms\n", out.c_str(),
                r.plan.steps.size(), r.rotation_cycles, r.translation_cycles, 1e3 * seconds);
    if (r.lower_bound_moves > 0)
      std::printf("moves: %zu against a lower bound of %lld; object path %.6g against the straight %.6g\n",
                  r.plan.steps.size(), r.lower_bound_moves, r.path_length, r.straight_distance);
    if (r.captured)
      std::printf("capture: disc %d closes; succeeds from orientations [%.6g, %.6g] rad and positions within %.3g of "
                  "the nominal one\n",
                  r.capture.closing_disc, r.capture.theta_lo, r.capture.theta_hi, r.capture.position_margin);
    if (check) std::printf("exact verdict: certified (%.0f ms)\n", 1e3 * w.certify_seconds);
    else std::printf("exact verdict: not checked (--no-certify)\n");
  }
  return 0;
}

int run_demo(const std::string& out_dir, double radius, const std::string& method, bool as_json, bool complete) {
  const pl::Method chosen = parse_method(method);
  if (out_dir == "-") throw UsageError("--out: a folder, not standard output");
  Outputs files(true, {});  // the demo replaces its own files in its own folder
  const json table = kernel_demo(radius, out_dir, !as_json, files);
  const io::SceneSpec s = io::from_kernel(pl::paper_demo_scene(radius));
  const k::Pose gp = pl::paper_demo_goal();
  const std::array<io::Number, 3> goal{io::Number{io::format_double(gp.x), gp.x}, io::Number{io::format_double(gp.y), gp.y},
                                       io::Number{io::format_double(gp.theta), gp.theta}};
  json methods = json::object();
  pl::PlanResult chosen_result;
  double chosen_seconds = 0;
  std::string chosen_text;
  certify::Report chosen_report;
  for (pl::Method m : {pl::Method::Paper, pl::Method::Direct}) {
    pl::Options o;
    o.method = m;
    // Both verdicts of the plan as written: exact and floating point. A plan the exact
    // certifier does not certify is not written.
    const pipeline::CertifiedPlan c = run_pipeline(s, goal, o, true, false);
    require_solved(c.result);
    const pl::PlanResult& r = c.result;
    const double seconds = c.plan_seconds;
    const pipeline::WrittenPlan& w = c.written;
    methods[pl::to_string(m)] = plan_summary(r, m, seconds);
    if (w.report.verdict != certify::Verdict::Certified) {
      std::fprintf(stderr, "ics: demo (method %s): %s\n", pl::to_string(m), w.reason.c_str());
      return kNotCertifiedStatus;
    }
    files.add(out_dir + "/plan-" + pl::to_string(m) + ".json", w.text);
    methods[pl::to_string(m)]["certify_seconds"] = w.certify_seconds;
    methods[pl::to_string(m)]["exact_verdict"] = certify::to_string(w.report.verdict);
    methods[pl::to_string(m)]["fp_verdict"] = fp_plan_verdict(io::parse_plan(io::parse_json(w.text)));
    if (m == chosen) chosen_result = r, chosen_seconds = seconds, chosen_text = w.text, chosen_report = w.report;
  }
  if (complete) {
    // The direct method with the complete criterion (seconds, not milliseconds): a third column.
    pl::Options o;
    o.criterion = k::Criterion::Complete;
    // No fallback here: the column shows the complete criterion's own plan, or the demo fails.
    const pipeline::CertifiedPlan cp = run_pipeline(s, goal, o, true, false);
    require_solved(cp.result);
    const pipeline::WrittenPlan& w = cp.written;
    json& c = methods["direct-complete"];
    c = plan_summary(cp.result, pl::Method::Direct, cp.plan_seconds);
    if (w.report.verdict != certify::Verdict::Certified) {
      std::fprintf(stderr, "ics: demo (method direct, complete criterion): %s\n", w.reason.c_str());
      return kNotCertifiedStatus;
    }
    files.add(out_dir + "/plan-direct-complete.json", w.text);
    c["certify_seconds"] = w.certify_seconds;
    c["exact_verdict"] = certify::to_string(w.report.verdict);
    c["fp_verdict"] = fp_plan_verdict(io::parse_plan(io::parse_json(w.text)));
  }
  const std::string plan_path = out_dir + "/plan.json";
  files.add(plan_path, chosen_text);
  add_pictures(files, chosen_result, io::parse_plan(io::parse_json(chosen_text)), out_dir, "Paper demo", &chosen_report);
  files.write();
  json j = plan_summary(chosen_result, chosen, chosen_seconds);
  j["plan"] = plan_path;
  j["methods"] = methods;
  j["paper"] = {{"max_translation_step", 0.092}, {"max_rotation_step_deg", 14.98}, {"steps", 28}, {"plan_seconds", "< 1 (200 MHz PC)"}};
  j["maxics"] = table;
  if (as_json) {
    print_json(j);
    return 0;
  }
  std::printf("\nThe paper's experiment: start (0, 0, 0), goal (-1, 0.5, pi/3), homes 1.5 out, r = %g\n", radius);
  std::printf("  %-34s %-10s %-10s %-10s%s\n", "", "paper", "method", "method", complete ? " direct,   " : "");
  std::printf("  %-34s %-10s %-10s %-10s%s\n", "", "(printed)", "paper", "direct", complete ? " complete  " : "");
  auto row = [&](const char* name, const char* key, const char* printed, double scale) {
    std::printf("  %-34s %-10s %-10.5g %-10.5g", name, printed, methods["paper"][key].get<double>() * scale,
                methods["direct"][key].get<double>() * scale);
    if (complete) std::printf(" %-10.5g", methods["direct-complete"][key].get<double>() * scale);
    std::printf("\n");
  };
  auto words = [&](const char* name, const char* key) {
    std::printf("  %-34s %-10s %-10s %-10s", name, "-", methods["paper"][key].get<std::string>().c_str(),
                methods["direct"][key].get<std::string>().c_str());
    if (complete) std::printf(" %-10s", methods["direct-complete"][key].get<std::string>().c_str());
    std::printf("\n");
  };
  row("translation per cycle", "max_translation_step", "0.092", 1);
  row("rotation per cycle (degrees)", "max_rotation_step_deg", "14.98", 1);
  row("disc moves", "steps", "28", 1);
  row("planning time (ms)", "plan_seconds", "< 1000", 1e3);
  row("exact certification time (ms)", "certify_seconds", "-", 1e3);
  words("verdict, exact", "exact_verdict");
  words("verdict, floating point", "fp_verdict");
  std::printf("wrote %s (method %s; both methods' plans as plan-paper.json, plan-direct.json%s), configurations.svg, translation-cycle.svg, rotation-cycle.svg, viewer.html,\n"
              "      grasp.svg and curves.svg in %s\n",
              plan_path.c_str(), pl::to_string(chosen), complete ? ", the complete criterion's as plan-direct-complete.json" : "",
              out_dir.c_str());
  return 0;
}

}  // namespace

void add_planner_commands(CLI::App& app, std::function<int()>& action) {
  struct Opts {
    std::string scene, goal, out, svg_dir, method = "direct", demo_out = "demo-out", criterion = "ics";
    int top = 5, max_moves = 20000;
    double slack = pl::Options{}.slack;
    bool json = false, force = false, no_certify = false, complete = false;
    double radius = 0.0;
  };
  auto o = std::make_shared<Opts>();

  auto* gr = app.add_subcommand("grasp", "rank immobilizing three-edge grasps of the scene's polygon");
  gr->add_option("scene", o->scene, "scene file (a polygon is enough)")->required();
  gr->add_option("--top", o->top, "how many grasps to list (default 5)");
  gr->add_flag("--json", o->json, "print one JSON object");
  gr->callback([o, &action] { action = [o] { return run_grasp(o->scene, o->top, o->json); }; });

  auto* pn = app.add_subcommand("plan", "plan capture, rotation and translation to a goal pose");
  pn->add_option("scene", o->scene, "scene file: discs immobilizing the object, or home positions")->required();
  pn->add_option("--goal", o->goal, "goal pose X,Y,THETA (radians)")->required();
  pn->add_option("-o,--output", o->out, "plan file to write (- for standard output)")->required();
  pn->add_option("--svg-dir", o->svg_dir, "also write pictures and the plan viewer (viewer.html) into this folder");
  pn->add_option("--method", o->method, "paper or direct (default direct)");
  pn->add_option("--criterion", o->criterion,
                 "ics (the paper's; default) or complete (every move caged under the complete criterion: longer "
                 "moves, slower planning; the plan names its criterion for `ics certify`)")
      ->check(CLI::IsMember({"ics", "complete"}));
  pn->add_flag("--force", o->force, "replace an existing plan file and pictures");
  pn->add_flag("--json", o->json, "print one JSON object");
  pn->add_flag("--no-certify", o->no_certify, "skip the exact certification of the plan before it is written");
  pn->add_option("--max-moves", o->max_moves, "fail cleanly when the plan needs more moves (default 20000)");
  pn->add_option("--slack", o->slack,
                 "closing moves stop this far short of immobilization, relative to the diameter (default 1e-9)");
  pn->footer("Exit status: 0 planned and certified, 2 invalid input or no plan, 5 the plan is not certified exactly "
             "(nothing is written).");
  pn->callback([o, &action] {
    action = [o] {
      return run_plan(o->scene, o->goal, o->out, o->svg_dir, o->method, o->force, o->json, !o->no_certify, o->max_moves,
                      o->slack, o->criterion);
    };
  });

  auto* dm = app.add_subcommand("demo", "the paper's experiment: plan the unit triangle from (0,0,0) to (-1,0.5,pi/3)");
  dm->add_option("--out", o->demo_out, "output folder (default demo-out; its files are replaced)");
  dm->add_option("--radius", o->radius, "disc radius (default 0)")->check(CLI::NonNegativeNumber);
  dm->add_option("--method", o->method, "method of the written plan: paper or direct (default direct)");
  dm->add_flag("--json", o->json, "print one JSON object");
  dm->add_flag("--complete", o->complete,
               "add a column: the direct method with the complete criterion (plan-direct-complete.json; seconds)");
  dm->callback([o, &action] {
    action = [o] { return run_demo(o->demo_out, o->radius, o->method, o->json, o->complete); };
  });
}

}  // namespace ics::apps
