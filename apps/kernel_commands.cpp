// `ics maxics`, `ics curves`, `ics show` and the kernel part of `ics demo`.
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "ics/certify/certify.hpp"
#include "ics/io/error.hpp"
#include "ics/io/scene_io.hpp"
#include "ics/figures/plan_pictures.hpp"
#include "ics/kernel/complete.hpp"
#include "ics/kernel/max_ics.hpp"
#include "ics/planner/frame.hpp"
#include "ics/figures/pictures.hpp"

namespace ics::apps {
using namespace ics::figures;
namespace k = ics::kernel;
using json = nlohmann::ordered_json;

std::vector<io::Number> parse_numbers(const std::string& text, size_t n, const std::string& what) {
  std::vector<io::Number> out;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    out.push_back(io::parse_number(part, what));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.size() != n)
    throw UsageError(what + ": expected " + std::to_string(n) + " comma-separated numbers, got \"" + text + "\"");
  return out;
}

std::vector<double> parse_tuple(const std::string& text, size_t n, const std::string& what) {
  std::vector<double> out;
  for (const io::Number& x : parse_numbers(text, n, what)) out.push_back(x.value);
  return out;
}

void make_dir(const std::string& dir) {
  std::string cur;
  for (size_t i = 0; i <= dir.size(); ++i) {
    if (i == dir.size() || dir[i] == '/') {
      if (!cur.empty()) {
        struct stat st {};
        if (stat(cur.c_str(), &st) != 0) {
          if (mkdir(cur.c_str(), 0755) != 0) throw UsageError("cannot create folder '" + cur + "'");
        } else if (!S_ISDIR(st.st_mode)) {
          throw UsageError("'" + cur + "' exists and is not a folder");
        }
      }
    }
    if (i < dir.size()) cur += dir[i];
  }
}

void write_text(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::cout << text;
    return;
  }
  const size_t slash = path.rfind('/');
  if (slash != std::string::npos && slash > 0) make_dir(path.substr(0, slash));
  std::ofstream out(path);
  if (!out) throw UsageError("cannot write '" + path + "'");
  out << text;
  if (!out) throw UsageError("cannot write '" + path + "'");
}

void Outputs::add(const std::string& path, std::string text) {
  for (const auto& [p, t] : files_)
    if (p == path && path != "-") throw UsageError("'" + path + "' is named twice as an output");
  files_.emplace_back(path, std::move(text));
}

void Outputs::check() const {
  for (const auto& [path, text] : files_) {
    if (path == "-") continue;
    struct stat out {};
    const bool exists = stat(path.c_str(), &out) == 0;
    for (const auto& in : inputs_) {
      struct stat st {};
      if (in == path || (exists && stat(in.c_str(), &st) == 0 && st.st_dev == out.st_dev && st.st_ino == out.st_ino))
        throw UsageError("refusing to write over the input file '" + path + "'");
    }
    if (exists && S_ISDIR(out.st_mode)) throw UsageError("'" + path + "' is a directory");
    if (exists && !force_) throw UsageError("'" + path + "' exists; pass --force to replace it");
  }
}

void Outputs::write() const {
  check();  // every target before the first one is written: nothing is half done
  for (const auto& [path, text] : files_) write_text(path, text);
}

void write_output(const std::string& path, const std::string& text, bool force, const std::vector<std::string>& inputs) {
  Outputs out(force, inputs);
  out.add(path, text);
  out.write();
}

void print_json(const nlohmann::ordered_json& report) {
  nlohmann::ordered_json j{{"version", ICS_VERSION}};
  for (const auto& [key, value] : report.items())
    if (key != "version") j[key] = value;
  std::cout << j.dump(2) << "\n";
}

namespace {

/// A scene file checked in the object's frame (so that a small object far away is judged at its
/// own scale), then in world doubles for pictures; `local` and `scale` receive the frame's view.
k::Scene load_kernel_scene(const std::string& path, double tolerance, k::Scene* local = nullptr, double* scale = nullptr) {
  const io::SceneSpec spec = io::load_scene(path);
  const planner::PlanFrame frame = planner::PlanFrame::of_scene(spec);
  const k::Scene checked = planner::checked_local_scene(spec, frame, tolerance);
  if (local) *local = checked;
  if (scale) *scale = frame.scale();
  return io::to_kernel(spec);
}

json event_json(const k::Scene& s, const k::MaxIcsResult& r) {
  json e;
  e["kind"] = r.event.kind == k::CageEvent::Kind::Crossing ? "crossing" : "immobilized";
  e["source"] = k::canonical_source(r.event.source);
  if (r.event.kind == k::CageEvent::Kind::Crossing) {
    e["pair"] = {r.event.condition.i, r.event.condition.j};
    e["edge"] = s.contact_edges[r.event.condition.i];
    e["edge_end"] = r.event.condition.end;
    e["vertex"] = (s.contact_edges[r.event.condition.i] + r.event.condition.end) % s.polygon.size();
  }
  e["theta"] = r.event.theta;
  e["delta"] = r.event.delta;
  return e;
}

std::string describe_event(const k::Scene& s, const k::MaxIcsResult& r) {
  const auto& c = r.event.condition;
  const int edge = s.contact_edges[c.i];
  char b[96];
  std::snprintf(b, sizeof b, " at theta = %.10g rad, delta = %.10g", r.event.theta, r.event.delta);
  return k::describe_event(r.event.kind == k::CageEvent::Kind::Immobilized, c.i, c.j, edge,
                           static_cast<int>((edge + c.end) % s.polygon.size()), r.event.source) +
         b;
}

k::MaxIcsResult checked_max_ics(const k::Scene& s, int disc, const k::Vec2& dir, double tol) {
  k::KernelOptions opt;
  opt.overlap_tolerance = tol;
  k::MaxIcsResult r = k::max_ics(s, disc, dir, opt);
  // The fields every command names for these failures (the exact commands use the same).
  switch (r.status) {
    case k::MaxIcsStatus::Ok: return r;
    case k::MaxIcsStatus::NotSpanning: throw io::InputError("contact_edges", r.message);
    case k::MaxIcsStatus::Overlap:
    case k::MaxIcsStatus::NotCaged: throw io::InputError("discs", r.message);
    case k::MaxIcsStatus::ClosesGrasp: throw io::InputError("--dir", r.message);
    case k::MaxIcsStatus::InvalidInput: break;
  }
  throw UsageError(r.message);
}

/// --dir DX,DY as exact number text.
std::pair<io::Number, io::Number> exact_direction(const std::string& dir_text) {
  const size_t comma = dir_text.find(',');
  if (comma == std::string::npos || dir_text.find(',', comma + 1) != std::string::npos)
    throw UsageError("--dir: expected DX,DY, got \"" + dir_text + "\"");
  return {io::parse_number(dir_text.substr(0, comma), "--dir"), io::parse_number(dir_text.substr(comma + 1), "--dir")};
}

int run_exact_maxics(const std::string& path, int disc, const std::string& dir_text, bool as_json, int digits,
                     bool exact_only) {
  const io::SceneSpec spec = io::load_scene(path);
  const auto [dx, dy] = exact_direction(dir_text);
  const certify::ExactMaxIcs r = certify::exact_max_ics(spec, disc, dx, dy, digits, exact_only);
  const bool immobilized = r.event == "immobilized";
  const std::string words = k::describe_event(immobilized, r.i, r.j, r.edge, r.vertex, r.event);
  if (as_json) {
    json j{{"max_ics", r.value}, {"interval", {r.lo, r.hi}}, {"disc", disc}, {"digits", digits}, {"arithmetic", "exact"},
           {"decided_by", certify::to_string(r.decided_by)}};
    j["event"] = {{"kind", immobilized ? "immobilized" : "crossing"}, {"source", k::canonical_source(r.event)}};
    if (r.i >= 0) {
      j["event"]["pair"] = {r.i, r.j};
      j["event"]["edge"] = r.edge;
      j["event"]["edge_end"] = r.end;
      j["event"]["vertex"] = r.vertex;
    }
    j["event"]["description"] = words;
    print_json(j);
  } else {
    std::printf("MaxICS = %s (exact, correctly rounded; in [%s, %s])\nevent: %s\n", r.value.c_str(), r.lo.c_str(),
                r.hi.c_str(), words.c_str());
  }
  return 0;
}

/// The complete criterion's MaxICS bracketed rigorously (a certified plan below, a proven escape above).
int run_exact_complete_maxics(const std::string& path, int disc, const std::string& dir_text, bool as_json,
                              int digits) {
  const io::SceneSpec spec = io::load_scene(path);
  const auto [dx, dy] = exact_direction(dir_text);
  const certify::ExactMaxIcs r = certify::exact_complete_max_ics(spec, disc, dx, dy, digits);
  const bool squeeze = r.event == "squeeze";
  const bool width = std::isfinite(r.width);
  char wbuf[120] = "";
  if (width) std::snprintf(wbuf, sizeof wbuf, ", their distance reaching the object's width plus 2r (%.15g)", r.width);
  const bool located = squeeze && r.squeeze_edges.size() == 3;
  std::string edges_text;
  if (located)
    edges_text = " (discs 0, 1, 2 against edges " + std::to_string(r.squeeze_edges[0]) + ", " +
                 std::to_string(r.squeeze_edges[1]) + ", " + std::to_string(r.squeeze_edges[2]) +
                 " of the object: the triangle of their contact lines closes, a root of a quadratic)";
  const std::string words = squeeze ? "the hole shrinks to nothing: the object is squeezed" + edges_text
                                    : "the object passes between discs " + std::to_string(r.i) + " and " +
                                          std::to_string(r.j) + wbuf;
  if (as_json) {
    json j{{"max_ics", r.value},   {"interval", {r.lo, r.hi}},  {"criterion", "complete"},
           {"disc", disc},         {"arithmetic", "exact"},     {"decided_by", certify::to_string(r.decided_by)},
           {"fp_max_ics", r.value_double}};
    j["event"] = {{"kind", r.event}, {"description", words}};
    if (!squeeze) j["event"]["pair"] = {r.i, r.j};
    if (width) j["event"]["width"] = r.width;
    if (located) j["event"]["edges"] = r.squeeze_edges;
    print_json(j);
  } else if (located) {
    std::printf("MaxICS = %s (complete criterion, exact: the root of a quadratic where the object's hole closes, "
                "in [%s, %s]; caged up to it, no room left at it)\nevent: %s\n",
                r.value.c_str(), r.lo.c_str(), r.hi.c_str(), words.c_str());
  } else {
    std::printf("MaxICS = %s (complete criterion, rigorous bracket [%s, %s]: a certified move to the lower end, a "
                "proven %s below the upper)\nevent: %s\n",
                r.value.c_str(), r.lo.c_str(), r.hi.c_str(), squeeze ? "squeeze" : "escape", words.c_str());
  }
  return 0;
}

/// The MaxICS of a scene file, computed in the object's frame (a translation and a power-of-two
/// scale: exact) and reported in the scene's units: for `ics maxics` and `ics curves` alike (in
/// the scene's doubles a grasp 5e5 from the origin overlapped its discs by their rounding, and
/// `ics curves`, which took it there, refused what `ics maxics` accepts). *world: the scene as
/// written; *dir: the direction parsed (after the scene, whose errors come first).
k::MaxIcsResult max_ics_of_file(const std::string& path, int disc, const std::string& dir_text, double tol,
                                k::Scene* world, k::Vec2* dir) {
  k::Scene local;
  double scale = 1;
  *world = load_kernel_scene(path, tol, &local, &scale);
  const auto d = parse_tuple(dir_text, 2, "--dir");
  *dir = k::Vec2(d[0], d[1]);
  k::MaxIcsResult r = checked_max_ics(local, disc, *dir, tol);
  r.max_ics *= scale;
  r.event.delta *= scale;
  r.start_gap *= scale;
  return r;
}

int run_maxics(const std::string& path, int disc, const std::string& dir_text, bool as_json, double tol) {
  k::Scene s;
  k::Vec2 dir;
  const k::MaxIcsResult r = max_ics_of_file(path, disc, dir_text, tol, &s, &dir);
  // A start whose contact normals miss each other is a loose cage, not an immobilizing grasp (as
  // `ics plan` requires): said, so that the figure is not read as the paper's MaxICS of a grasp.
  const bool loose = r.start_gap > tol * k::diameter(s.polygon);
  if (as_json) {
    json j;
    j["max_ics"] = r.max_ics;
    j["event"] = event_json(s, r);
    j["disc"] = disc;
    j["dir"] = {dir.normalized().x(), dir.normalized().y()};
    j["snapped_start"] = r.snapped_start;
    j["start_gap"] = r.start_gap;
    j["arithmetic"] = "double";
    print_json(j);
  } else {
    std::printf("MaxICS = %.12g\n", r.max_ics);
    std::printf("event: %s\n", describe_event(s, r).c_str());
    if (r.snapped_start)
      std::printf("note: the discs overlap the object by %.3g (within tolerance): treated as immobilizing\n",
                  -r.start_gap);
    if (loose)
      std::printf("note: the start is not an immobilizing grasp (its contact normals miss by %.6g): MaxICS from "
                  "this loose cage; `ics grasp` finds immobilizing ones\n",
                  r.start_gap);
  }
  return 0;
}

/// MaxICS under the complete criterion (floating point), in the object's frame like run_maxics.
int run_complete_maxics(const std::string& path, int disc, const std::string& dir_text, bool as_json, double tol) {
  k::Scene local;
  double scale = 1;
  load_kernel_scene(path, tol, &local, &scale);
  const auto d = parse_tuple(dir_text, 2, "--dir");
  const k::Vec2 dir(d[0], d[1]);
  if (disc < 0 || disc > 2) throw UsageError("--disc: must be 0, 1 or 2");
  k::CompleteMotionOptions opts;
  opts.cage.contact_tolerance = std::max(tol, 1e-12);
  const k::CompleteMaxIcs r = k::max_ics_complete(local, disc, dir, opts);
  switch (r.status) {
    case k::MaxIcsStatus::Ok: break;
    case k::MaxIcsStatus::NotCaged:
    case k::MaxIcsStatus::Overlap: throw io::InputError("discs", r.message);
    default: throw UsageError(r.message);
  }
  const k::MaxIcsResult ics = k::max_ics(local, disc, dir, k::KernelOptions{tol});
  if (as_json) {
    json j;
    j["max_ics"] = r.max_ics * scale;
    j["criterion"] = "complete";
    j["event"] = {{"kind", k::to_string(r.event.kind)}, {"theta", r.event.theta}};
    if (r.event.i >= 0) j["event"]["pair"] = {r.event.i, r.event.j};
    j["event"]["description"] = r.message;
    j["disc"] = disc;
    j["dir"] = {dir.normalized().x(), dir.normalized().y()};
    j["start_interval"] = {r.start.lo, r.start.hi};
    if (ics.status == k::MaxIcsStatus::Ok) j["ics_max_ics"] = ics.max_ics * scale;
    j["arithmetic"] = "double";
    j["steps"] = r.steps;
    print_json(j);
  } else {
    std::printf("MaxICS = %.12g (complete criterion)\n", r.max_ics * scale);
    std::printf("event: %s at theta = %.10g\n", r.message.c_str(), r.event.theta);
    if (ics.status == k::MaxIcsStatus::Ok)
      std::printf("the paper's criterion: %.12g (%+.2f%%)\n", ics.max_ics * scale,
                  100.0 * (r.max_ics / ics.max_ics - 1));
    if (ics.status == k::MaxIcsStatus::Ok && ics.start_gap > tol * k::diameter(local.polygon))
      std::printf("note: the start is not an immobilizing grasp (its contact normals miss by %.6g): MaxICS from "
                  "this loose cage; `ics grasp` finds immobilizing ones\n",
                  ics.start_gap * scale);
  }
  return 0;
}

int run_curves(const std::string& path, int disc, const std::string& dir_text, const std::string& out, double tol,
               bool force) {
  k::Scene s;
  k::Vec2 dir;
  const k::MaxIcsResult r = max_ics_of_file(path, disc, dir_text, tol, &s, &dir);
  write_output(out, curves_picture(s, disc, dir, r).str(), force, {path});
  if (out != "-") std::printf("wrote %s (MaxICS = %.12g)\n", out.c_str(), r.max_ics);
  return 0;
}

int run_show(const std::string& path, const std::string& out, double tol, bool force) {
  const io::JsonValue doc = io::parse_json(io::read_file(path));
  std::string picture;
  if (doc.type == io::JsonValue::Type::Object && doc.find("format")) {
    // A plan: its immobilized configurations over the start (as in Fig. 8).
    picture = plan_picture(io::parse_plan(doc), path);
  } else {
    const io::SceneSpec spec = io::parse_scene(doc, "", false);
    if (!spec.discs && !spec.grasp_at) {
      k::Scene s;
      for (const auto& p : spec.polygon) s.polygon.emplace_back(p[0].value, p[1].value);
      s.object_pose = {spec.object_pose[0].value, spec.object_pose[1].value, spec.object_pose[2].value};
      if (auto e = k::validate_polygon(s.polygon)) throw io::InputError(e->field, e->message);
      picture = scene_picture(s, path + " (polygon only)", 0.0, false).str();
    } else {
      // Checked in the object's frame, as `ics maxics` checks it (in the scene's doubles a grasp
      // 5e5 from the origin overlapped its discs by their rounding); drawn as written.
      planner::checked_local_scene(spec, planner::PlanFrame::of_scene(spec), tol);
      picture = scene_picture(io::to_kernel(spec), path).str();
    }
  }
  write_output(out, picture, force, {path});
  if (out != "-") std::printf("wrote %s\n", out.c_str());
  return 0;
}

}  // namespace

nlohmann::ordered_json kernel_demo(double radius, const std::string& out_dir, bool print, Outputs& files) {
  const k::Scene s = k::paper_triangle_scene(radius);
  json rows = json::array();
  if (print) {
    std::printf("MaxICS of the paper's grasp (unit equilateral triangle, midpoint contacts, r = %g):\n", radius);
    std::printf("  %-5s %-28s %-12s %-12s %s\n", "disc", "direction", "MaxICS", "complete", "event (paper's criterion)");
  }
  for (int i = 0; i < 3; ++i) {
    const k::Vec2 n = k::inward_normal(s.polygon, s.contact_edges[i]);
    std::vector<std::pair<std::string, k::Vec2>> dirs = {{"outward normal of own edge", -n}};
    for (int j = 0; j < 3; ++j)
      if (j != i) dirs.push_back({"inward normal of disc " + std::to_string(j), k::inward_normal(s.polygon, j)});
    for (const auto& [name, dir] : dirs) {
      const k::MaxIcsResult r = k::max_ics(s, i, dir);
      // The complete criterion (can the object get away at all), in floating point.
      const k::CompleteMaxIcs c = k::max_ics_complete(s, i, dir);
      json row{{"disc", i}, {"direction", name}, {"dir", {dir.x(), dir.y()}}};
      if (r.status == k::MaxIcsStatus::Ok) {
        row["max_ics"] = r.max_ics;
        row["event"] = event_json(s, r);
      } else {
        row["max_ics"] = nullptr;
        row["status"] = k::to_string(r.status);
      }
      row["complete_max_ics"] = c.status == k::MaxIcsStatus::Ok ? json(c.max_ics) : json(nullptr);
      if (c.status == k::MaxIcsStatus::Ok) row["complete_event"] = k::to_string(c.event.kind);
      rows.push_back(row);
      if (print)
        std::printf("  %-5d %-28s %-12s %-12s %s\n", i, name.c_str(),
                    r.status == k::MaxIcsStatus::Ok ? std::to_string(r.max_ics).c_str() : "-",
                    c.status == k::MaxIcsStatus::Ok ? std::to_string(c.max_ics).c_str() : "-",
                    r.status == k::MaxIcsStatus::Ok ? describe_event(s, r).c_str() : k::to_string(r.status));
    }
  }
  const k::Vec2 dir0 = -k::inward_normal(s.polygon, 0);
  const k::MaxIcsResult r0 = k::max_ics(s, 0, dir0);
  files.add(out_dir + "/grasp.svg", scene_picture(s, "Paper grasp: contacts at edge midpoints").str());
  files.add(out_dir + "/curves.svg", curves_picture(s, 0, dir0, r0).str());
  return rows;
}

CLI::Validator tolerance_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != 0 || !std::isfinite(v) || v < 0 || v >= 1e-2)
          return "must be a number in [0, 0.01), got \"" + text + "\"";
        return "";
      },
      "TOLERANCE in [0, 0.01)");
}

void add_kernel_commands(CLI::App& app, std::function<int()>& action) {
  struct Opts {
    std::string scene, dir, out = "curves.svg", demo_out = "demo-out", criterion = "ics";
    int disc = 0, digits = 30;
    bool json = false, exact = false, force = false, exact_only = false;
    double tol = k::kDefaultOverlapTolerance, radius = 0.0;
  };
  auto o = std::make_shared<Opts>();

  auto* mx = app.add_subcommand("maxics", "largest safe travel of one disc along a direction (MaxICS)");
  mx->add_option("scene", o->scene, "scene file")->required();
  mx->add_option("--disc", o->disc, "moving disc 0, 1 or 2")->required();
  mx->add_option("--dir", o->dir, "direction DX,DY (normalised)")->required();
  mx->add_flag("--json", o->json, "print one JSON object");
  mx->add_option("--tolerance", o->tol, "overlap tolerance relative to the polygon's diameter (default 1e-9)")
      ->check(tolerance_check());
  mx->add_flag("--exact", o->exact, "exact arithmetic: an isolating interval of MaxICS (no tolerance)");
  mx->add_option("--digits", o->digits, "significant digits of the exact value (default 30)");
  mx->add_flag("--exact-only", o->exact_only,
               "with --exact: Sturm sequences over exact numbers only (no interval filter and MPFI refinement first)");
  mx->add_option("--criterion", o->criterion,
                 "ics (the paper's, sufficient only; default) or complete (can the object get away at all)")
      ->check(CLI::IsMember({"ics", "complete"}));
  mx->callback([o, &action] {
    action = [o] {
      if (o->criterion == "complete") {
        if (o->exact && o->exact_only) throw UsageError("--exact-only: the paper's criterion only");
        if (o->exact) return run_exact_complete_maxics(o->scene, o->disc, o->dir, o->json, o->digits);
        return run_complete_maxics(o->scene, o->disc, o->dir, o->json, o->tol);
      }
      return o->exact ? run_exact_maxics(o->scene, o->disc, o->dir, o->json, o->digits, o->exact_only)
                      : run_maxics(o->scene, o->disc, o->dir, o->json, o->tol);
    };
  });

  auto* cv = app.add_subcommand("curves", "plot the contact and critical curves in (theta, delta)");
  cv->add_option("scene", o->scene, "scene file")->required();
  cv->add_option("--disc", o->disc, "moving disc 0, 1 or 2")->required();
  cv->add_option("--dir", o->dir, "direction DX,DY")->required();
  cv->add_option("--svg", o->out, "output SVG file")->required();
  cv->add_option("--tolerance", o->tol, "overlap tolerance relative to the polygon's diameter")->check(tolerance_check());
  cv->add_flag("--force", o->force, "replace an existing SVG file");
  cv->callback([o, &action] {
    action = [o] { return run_curves(o->scene, o->disc, o->dir, o->out, o->tol, o->force); };
  });

  auto* sh = app.add_subcommand("show", "draw the polygon, discs, contact edges and normals");
  sh->add_option("scene", o->scene, "scene, polygon or plan file")->required();
  sh->add_option("--svg", o->out, "output SVG file")->required();
  sh->add_option("--tolerance", o->tol, "overlap tolerance relative to the polygon's diameter")->check(tolerance_check());
  sh->add_flag("--force", o->force, "replace an existing SVG file");
  sh->callback([o, &action] { action = [o] { return run_show(o->scene, o->out, o->tol, o->force); }; });

}

}  // namespace ics::apps
