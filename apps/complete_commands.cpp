// `ics caged`, `ics escape`, `ics capture-region`: the complete caging criterion (COMPLETE.md).
#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "ics/figures/complete_pictures.hpp"
#include "ics/io/error.hpp"
#include "ics/io/scene_io.hpp"
#include "ics/kernel/escape.hpp"
#include "ics/planner/scene_cage.hpp"

namespace ics::apps {
using namespace ics::figures;
namespace k = ics::kernel;
using json = nlohmann::ordered_json;

namespace {
/// The last component of a path (captions stay short wherever the file lives).
std::string file_name(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// The scene in its frame: the complete criterion decides the scene as written wherever it sits.
planner::FramedScene load_scene_for_complete(const std::string& path) {
  return planner::framed_scene(io::load_scene(path));
}

json contacts_json(const std::vector<k::FeatureContact>& cs) {
  json a = json::array();
  for (const auto& c : cs) a.push_back({{"disc", c.disc}, {c.vertex ? "vertex" : "edge", c.index}});
  return a;
}

json end_json(const k::HoleEnd& e) {
  json j{{"kind", k::to_string(e.kind)}, {"theta", e.theta}};
  if (e.i >= 0) j["pair"] = {e.i, e.j};
  if (!e.contacts.empty()) j["contacts"] = contacts_json(e.contacts);
  return j;
}

std::string end_words(const k::HoleEnd& e) {
  char b[200];
  switch (e.kind) {
    case k::HoleEnd::Kind::Jam: std::snprintf(b, sizeof b, "jam at theta = %.10g", e.theta); break;
    case k::HoleEnd::Kind::Opening:
      std::snprintf(b, sizeof b, "opening between discs %d and %d at theta = %.10g", e.i, e.j, e.theta);
      break;
    case k::HoleEnd::Kind::Critical:
      std::snprintf(b, sizeof b, "critical (jam and opening of %d, %d) at theta = %.10g", e.i, e.j, e.theta);
      break;
    case k::HoleEnd::Kind::None: std::snprintf(b, sizeof b, "none (the whole circle)"); break;
  }
  return b;
}

json cage_json(const k::CompleteCage& c) {
  json j{{"criterion", "complete"}, {"status", k::to_string(c.status)}, {"caged", c.caged()}, {"message", c.message}};
  if (c.status == k::CompleteStatus::Escapes) j["reason"] = k::to_string(c.reason);
  j["interval"] = {c.lo, c.hi};
  j["whole_circle"] = c.whole_circle;
  j["lower"] = end_json(c.lower);
  j["upper"] = end_json(c.upper);
  j["margin"] = c.margin;
  if (c.caged()) j["margin_at"] = {{"theta", c.margin_theta}, {"pair", {c.margin_pair[0], c.margin_pair[1]}}};
  return j;
}

void require_usable(const k::CompleteCage& c) {
  if (c.status == k::CompleteStatus::InvalidInput) throw UsageError(c.message);
  if (c.status == k::CompleteStatus::Collides) throw io::InputError("discs", c.message);
}

/// The complete test's options for --tolerance (relative to the diameter), as `ics maxics` takes it.
k::CompleteOptions cage_options(double tolerance) {
  k::CompleteOptions o;
  o.contact_tolerance = std::max(tolerance, 1e-12);
  return o;
}

int run_caged(const std::string& path, bool as_json, double tolerance) {
  const k::CompleteCage c = planner::caged(load_scene_for_complete(path), cage_options(tolerance));
  require_usable(c);
  if (as_json) {
    print_json(cage_json(c));
  } else {
    std::printf("%s (complete criterion)\n", c.caged() ? "caged" : "escapes");
    std::printf("%s\n", c.message.c_str());
    if (c.status == k::CompleteStatus::Caged || c.reason == k::EscapeReason::Opening) {
      std::printf("orientations [%.10g, %.10g]%s\n", c.lo, c.hi, c.whole_circle ? " (the whole circle)" : "");
      std::printf("lower end: %s\nupper end: %s\n", end_words(c.lower).c_str(), end_words(c.upper).c_str());
    }
    if (c.caged())
      std::printf("margin %.6g (pair %d, %d at theta = %.10g)\n", c.margin, c.margin_pair[0], c.margin_pair[1],
                  c.margin_theta);
  }
  return c.caged() ? 0 : 1;
}

int run_escape(const std::string& path, bool as_json, const std::string& svg, bool force, double tolerance) {
  const planner::FramedScene scene = load_scene_for_complete(path);
  const k::Scene& s = scene.world;
  k::EscapeOptions eo;
  eo.cage = cage_options(tolerance);
  const k::EscapePath e = planner::escape_path(scene, eo);
  require_usable(e.cage);
  if (!svg.empty() && e.status == k::EscapeStatus::Found)
    write_output(svg, escape_picture(s, e, file_name(path) + ": escape path (complete criterion)").str(), force, {path});
  if (as_json) {
    json j{{"criterion", "complete"}, {"status", k::to_string(e.status)}, {"message", e.message}};
    if (e.status == k::EscapeStatus::Found) {
      j["reason"] = k::to_string(e.reason);
      json p = json::array();
      for (const auto& q : e.path) p.push_back({q.x, q.y, q.theta});
      j["path"] = p;
      j["clearance"] = e.clearance;
      j["length"] = e.length;
    }
    j["cage"] = cage_json(e.cage);
    print_json(j);
  } else if (e.status == k::EscapeStatus::Found) {
    std::printf("%s (complete criterion)\n", e.message.c_str());
    std::printf("path of %zu poses, centroid travel %.6g, smallest clearance after leaving the start %.3g\n",
                e.path.size(), e.length, e.clearance);
    if (!svg.empty() && svg != "-") std::printf("wrote %s\n", svg.c_str());
  } else {
    std::printf("%s\n", e.message.c_str());
  }
  switch (e.status) {
    case k::EscapeStatus::Found: return 0;
    case k::EscapeStatus::Caged: return 1;
    default: return 4;
  }
}

int run_capture_region(const std::string& path, const std::string& fixed, const std::string& svg, int grid, bool as_json,
                       bool force) {
  const planner::FramedScene scene = load_scene_for_complete(path);
  const k::Scene& s = scene.world;
  const auto ij = parse_tuple(fixed, 2, "--fixed");
  const int i = static_cast<int>(ij[0]), j = static_cast<int>(ij[1]);
  if (ij[0] != i || ij[1] != j || i < 0 || j < 0 || i > 2 || j > 2 || i == j)
    throw UsageError("--fixed: expected two different discs among 0, 1, 2, got \"" + fixed + "\"");
  if (grid < 4 || grid > 1000) throw UsageError("--grid: expected 4 to 1000 cells per side, got " + std::to_string(grid));
  const CaptureRegion r = capture_region(scene, i, j, grid);
  char caption[200];
  std::snprintf(caption, sizeof caption, "%s: where disc %d cages the object (discs %d, %d fixed; complete criterion)",
                file_name(path).c_str(), r.free_disc, i, j);
  write_output(svg, capture_region_picture(s, r, caption).str(), force, {path});
  if (as_json) {
    print_json({{"criterion", "complete"}, {"free_disc", r.free_disc}, {"grid", grid}, {"cell", r.cell},
                {"origin", {r.x0, r.y0}}, {"caged_cells", r.caged}, {"svg", svg}});
  } else if (svg != "-") {
    std::printf("wrote %s: %ld of %d positions of disc %d cage the object\n", svg.c_str(), r.caged, grid * grid,
                r.free_disc);
  }
  return 0;
}
}  // namespace

void add_complete_commands(CLI::App& app, std::function<int()>& action) {
  struct Opts {
    std::string scene, svg, fixed;
    bool json = false, force = false;
    int grid = 120;
    double tol = k::kDefaultOverlapTolerance;
  };
  auto o = std::make_shared<Opts>();
  auto* c = app.add_subcommand("caged", "decide the complete criterion: can the object get away? (exit 0 caged, 1 escapes)");
  c->add_option("scene", o->scene, "scene file")->required();
  c->add_flag("--json", o->json, "print one JSON object");
  c->add_option("--tolerance", o->tol,
                "contact tolerance relative to the polygon's diameter: discs overlapping the object by less "
                "touch it (default 1e-9)")
      ->check(tolerance_check());
  c->callback([o, &action] { action = [o] { return run_caged(o->scene, o->json, o->tol); }; });

  auto* e = app.add_subcommand("escape", "an explicit escape path of object poses (exit 0 found, 1 caged, 4 not found)");
  e->add_option("scene", o->scene, "scene file")->required();
  e->add_flag("--json", o->json, "print one JSON object with the path");
  e->add_option("--svg", o->svg, "draw the path to this SVG file");
  e->add_flag("--force", o->force, "replace an existing output file");
  e->add_option("--tolerance", o->tol, "contact tolerance relative to the polygon's diameter (default 1e-9)")
      ->check(tolerance_check());
  e->callback([o, &action] { action = [o] { return run_escape(o->scene, o->json, o->svg, o->force, o->tol); }; });

  auto* r = app.add_subcommand("capture-region", "where the third disc cages the object, two discs fixed");
  r->add_option("scene", o->scene, "scene file")->required();
  r->add_option("--fixed", o->fixed, "the two fixed discs I,J")->required();
  r->add_option("--svg", o->svg, "the picture to write")->required();
  r->add_option("--grid", o->grid, "cells per side (default 120)");
  r->add_flag("--json", o->json, "print one JSON object");
  r->add_flag("--force", o->force, "replace an existing output file");
  r->callback([o, &action] {
    action = [o] { return run_capture_region(o->scene, o->fixed, o->svg, o->grid, o->json, o->force); };
  });
}

}  // namespace ics::apps
