// `ics grasp`, `ics plan` and `ics demo`: thin layers over the planner.
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "ics/certify/certify.hpp"
#include "ics/io/error.hpp"
#include "ics/io/plan_io.hpp"
#include "ics/io/scene_io.hpp"
#include "ics/planner/manipulation.hpp"
#include "plan_pictures.hpp"

namespace ics::apps {
namespace k = ics::kernel;
namespace pl = ics::planner;
using json = nlohmann::ordered_json;

void write_output(const std::string& path, const std::string& text, bool force, const std::vector<std::string>& inputs) {
  struct stat out {};
  const bool exists = stat(path.c_str(), &out) == 0;
  for (const auto& in : inputs) {
    struct stat st {};
    if (exists && stat(in.c_str(), &st) == 0 && st.st_dev == out.st_dev && st.st_ino == out.st_ino)
      throw UsageError("refusing to write over the input file '" + path + "'");
  }
  if (exists && S_ISDIR(out.st_mode)) throw UsageError("'" + path + "' is a directory");
  if (exists && !force) throw UsageError("'" + path + "' exists; pass --force to replace it");
  write_text(path, text);
}

namespace {

constexpr double kPi = 3.14159265358979323846;

pl::Method parse_method(const std::string& m) {
  if (m == "paper") return pl::Method::Paper;
  if (m == "direct") return pl::Method::Direct;
  throw UsageError("--method: expected paper or direct, got \"" + m + "\"");
}

void require_solved(const pl::PlanResult& r) {
  if (r.status != pl::Status::Solved) throw UsageError(std::string(pl::to_string(r.status)) + ": " + r.message);
}

json plan_summary(const pl::PlanResult& r, pl::Method m, double seconds) {
  return json{{"method", pl::to_string(m)},
              {"max_translation_step", r.max_translation_step},
              {"max_rotation_step_deg", r.max_rotation_step * 180 / kPi},
              {"steps", r.plan.steps.size()},
              {"rotation_cycles", r.rotation_cycles},
              {"translation_cycles", r.translation_cycles},
              {"plan_seconds", seconds}};
}

/// Index range [first, last] of the first cycle whose labels start with `prefix` (and, for a
/// rotation, its corrections).
std::pair<int, int> first_cycle(const pl::Plan& p, const std::string& prefix, int moves) {
  for (size_t i = 0; i < p.steps.size(); ++i)
    if (p.steps[i].label.rfind(prefix, 0) == 0) {
      int last = static_cast<int>(i) + moves - 1;
      while (last + 1 < static_cast<int>(p.steps.size()) && p.steps[last + 1].label.rfind("rotate: correct", 0) == 0 &&
             prefix == "rotate")
        ++last;
      return {static_cast<int>(i), std::min(last, static_cast<int>(p.steps.size()) - 1)};
    }
  return {-1, -1};
}

void write_pictures(const pl::PlanResult& r, const std::string& dir, const std::string& title) {
  make_dir(dir);
  write_text(dir + "/configurations.svg", plan_snapshots_svg(r, title + ": immobilized configurations (Fig. 8)"));
  const auto tr = first_cycle(r.plan, "translate", 3);
  if (tr.first >= 0)
    write_text(dir + "/translation-cycle.svg",
               plan_stages_svg(r.plan, tr.first, tr.second, "One translation cycle (Fig. 9 b-d)"));
  const auto rot = first_cycle(r.plan, "rotate", 2);
  if (rot.first >= 0)
    write_text(dir + "/rotation-cycle.svg",
               plan_stages_svg(r.plan, rot.first, rot.second, "One rotation cycle with corrections (Fig. 9 e-i)"));
  write_text(dir + "/animation.html", plan_animation_html(r.plan, title));
}

pl::PlanResult timed_plan(const k::Scene& s, const k::Pose& goal, const pl::Options& o, double* seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  pl::PlanResult r = pl::plan_manipulation(s, goal, o);
  *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

int run_grasp(const std::string& path, int top, bool as_json) {
  const io::SceneSpec spec = io::load_scene(path, false);
  std::vector<k::Vec2> poly;
  for (const auto& p : spec.polygon) poly.emplace_back(p[0].value, p[1].value);
  if (top < 1) throw UsageError("--top: must be at least 1");
  const pl::GraspResult g = pl::select_grasps(poly, spec.disc_radius.value, top, pl::Options{});
  if (g.status != pl::Status::Solved) throw UsageError(std::string(pl::to_string(g.status)) + ": " + g.message);
  if (as_json) {
    json arr = json::array();
    for (const auto& x : g.grasps)
      arr.push_back({{"edges", x.edges},
                     {"at", x.at},
                     {"centre", {x.centre.x(), x.centre.y()}},
                     {"end_margin", x.end_margin},
                     {"translation_step", x.translation_step},
                     {"min_translation_step", x.rank_value}});
    std::cout << json{{"grasps", arr}}.dump(2) << "\n";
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
             const std::string& method, bool force, bool as_json) {
  const io::SceneSpec spec = io::load_scene(path);
  const k::Scene s = io::to_kernel(spec);
  const auto g = parse_tuple(goal_text, 3, "--goal");
  if (spec.grasp_at) {
    // A grasp given as contact fractions must immobilize the object: its normals must meet.
    if (auto e = k::validate_scene(s)) throw io::InputError(e->field, e->message);
    std::string why;
    const auto frame = k::make_cage_frame(s, &why);
    if (!frame) throw io::InputError("grasp.edges", why);
    const k::ImmobilizationCheck im = k::immobilization(*frame, s.discs);
    if (std::abs(im.gap) > k::kDefaultOverlapTolerance * k::diameter(s.polygon))
      throw io::InputError("grasp.at", "the grasp is not immobilizing: the contact normals do not meet (the slice "
                                       "stays open by " + std::to_string(im.gap) + "); use `ics grasp` to find one");
  }
  pl::Options o;
  o.method = parse_method(method);
  double seconds = 0;
  const pl::PlanResult r = timed_plan(s, {g[0], g[1], g[2]}, o, &seconds);
  require_solved(r);
  write_output(out, io::plan_to_json(pl::to_plan_spec(r.plan)) + "\n", force, {path});
  if (!svg_dir.empty()) write_pictures(r, svg_dir, path);
  json j = plan_summary(r, o.method, seconds);
  j.erase("plan_seconds");  // byte-identical output run to run; the text report gives the time
  j["plan"] = out;
  if (r.captured)
    j["capture"] = {{"closing_disc", r.capture.closing_disc},
                    {"opening", r.capture.opening},
                    {"orientation_tolerance", {r.capture.theta_lo, r.capture.theta_hi}},
                    {"position_margin", r.capture.position_margin}};
  if (as_json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("wrote %s: %zu steps (%d rotation cycles, %d translation cycles), planned in %.2f ms\n", out.c_str(),
                r.plan.steps.size(), r.rotation_cycles, r.translation_cycles, 1e3 * seconds);
    if (r.captured)
      std::printf("capture: disc %d closes; succeeds from orientations [%.6g, %.6g] rad and positions within %.3g of "
                  "the nominal one\n",
                  r.capture.closing_disc, r.capture.theta_lo, r.capture.theta_hi, r.capture.position_margin);
  }
  return 0;
}

int run_demo(const std::string& out_dir, double radius, const std::string& method, bool as_json) {
  const pl::Method chosen = parse_method(method);
  make_dir(out_dir);
  const json table = kernel_demo(radius, out_dir, !as_json);
  const k::Scene s = pl::paper_demo_scene(radius);
  json methods = json::object();
  pl::PlanResult chosen_result;
  double chosen_seconds = 0;
  for (pl::Method m : {pl::Method::Paper, pl::Method::Direct}) {
    pl::Options o;
    o.method = m;
    double seconds = 0;
    const pl::PlanResult r = timed_plan(s, pl::paper_demo_goal(), o, &seconds);
    require_solved(r);
    methods[pl::to_string(m)] = plan_summary(r, m, seconds);
    // Both verdicts of the plan as written: exact and floating point.
    const std::string text = io::plan_to_json(pl::to_plan_spec(r.plan)) + "\n";
    write_text(out_dir + "/plan-" + pl::to_string(m) + ".json", text);
    const io::PlanSpec written = io::parse_plan(io::parse_json(text));
    const auto t0 = std::chrono::steady_clock::now();
    const certify::Report rep = certify::certify_plan(written);
    methods[pl::to_string(m)]["certify_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    methods[pl::to_string(m)]["exact_verdict"] = certify::to_string(rep.verdict);
    methods[pl::to_string(m)]["fp_verdict"] = fp_plan_verdict(written);
    if (m == chosen) chosen_result = r, chosen_seconds = seconds;
  }
  const std::string plan_path = out_dir + "/plan.json";
  write_text(plan_path, io::plan_to_json(pl::to_plan_spec(chosen_result.plan)) + "\n");
  write_pictures(chosen_result, out_dir, "Paper demo");
  json j = plan_summary(chosen_result, chosen, chosen_seconds);
  j["plan"] = plan_path;
  j["methods"] = methods;
  j["paper"] = {{"max_translation_step", 0.092}, {"max_rotation_step_deg", 14.98}, {"steps", 28}, {"plan_seconds", "< 1 (200 MHz PC)"}};
  j["maxics"] = table;
  if (as_json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("\nThe paper's experiment: start (0, 0, 0), goal (-1, 0.5, pi/3), homes 1.5 out, r = %g\n", radius);
  std::printf("  %-34s %-10s %-10s %-10s\n", "", "paper", "method", "method");
  std::printf("  %-34s %-10s %-10s %-10s\n", "", "(printed)", "paper", "direct");
  auto row = [&](const char* name, const char* key, const char* printed, double scale) {
    std::printf("  %-34s %-10s %-10.5g %-10.5g\n", name, printed, methods["paper"][key].get<double>() * scale,
                methods["direct"][key].get<double>() * scale);
  };
  row("translation per cycle", "max_translation_step", "0.092", 1);
  row("rotation per cycle (degrees)", "max_rotation_step_deg", "14.98", 1);
  row("disc moves", "steps", "28", 1);
  row("planning time (ms)", "plan_seconds", "< 1000", 1e3);
  row("exact certification time (ms)", "certify_seconds", "-", 1e3);
  std::printf("  %-34s %-10s %-10s %-10s\n", "verdict, exact", "-", methods["paper"]["exact_verdict"].get<std::string>().c_str(),
              methods["direct"]["exact_verdict"].get<std::string>().c_str());
  std::printf("  %-34s %-10s %-10s %-10s\n", "verdict, floating point", "-", methods["paper"]["fp_verdict"].get<std::string>().c_str(),
              methods["direct"]["fp_verdict"].get<std::string>().c_str());
  std::printf("wrote %s (method %s; both methods' plans as plan-paper.json, plan-direct.json), configurations.svg, translation-cycle.svg, rotation-cycle.svg, animation.html,\n"
              "      grasp.svg and curves.svg in %s\n",
              plan_path.c_str(), pl::to_string(chosen), out_dir.c_str());
  return 0;
}

}  // namespace

void add_planner_commands(CLI::App& app, std::function<int()>& action) {
  struct Opts {
    std::string scene, goal, out, svg_dir, method = "direct", demo_out = "demo-out";
    int top = 5;
    bool json = false, force = false;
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
  pn->add_option("-o,--output", o->out, "plan file to write")->required();
  pn->add_option("--svg-dir", o->svg_dir, "also write pictures and an animation into this folder");
  pn->add_option("--method", o->method, "paper or direct (default direct)");
  pn->add_flag("--force", o->force, "replace an existing plan file");
  pn->add_flag("--json", o->json, "print one JSON object");
  pn->callback([o, &action] {
    action = [o] { return run_plan(o->scene, o->goal, o->out, o->svg_dir, o->method, o->force, o->json); };
  });

  auto* dm = app.add_subcommand("demo", "the paper's experiment: plan the unit triangle from (0,0,0) to (-1,0.5,pi/3)");
  dm->add_option("--out", o->demo_out, "output folder (default demo-out; its files are replaced)");
  dm->add_option("--radius", o->radius, "disc radius (default 0)")->check(CLI::NonNegativeNumber);
  dm->add_option("--method", o->method, "method of the written plan: paper or direct (default direct)");
  dm->add_flag("--json", o->json, "print one JSON object");
  dm->callback([o, &action] { action = [o] { return run_demo(o->demo_out, o->radius, o->method, o->json); }; });
}

}  // namespace ics::apps
