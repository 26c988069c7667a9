// The Python module's compiled part (_ics): scenes, MaxICS, curves, grasps, plans, certification.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "ics/certify/batch.hpp"
#include "ics/certify/certify.hpp"
#include "ics/io/error.hpp"
#include "ics/io/json.hpp"
#include "ics/io/plan_io.hpp"
#include "ics/io/scene_io.hpp"
#include "ics/kernel/cage.hpp"
#include "ics/kernel/complete.hpp"
#include "ics/kernel/escape.hpp"
#include "ics/kernel/max_ics.hpp"
#include "ics/pipeline/certified_plan.hpp"
#include "ics/planner/frame.hpp"
#include "ics/planner/grasp.hpp"
#include "ics/planner/manipulation.hpp"
#include "ics/planner/scene_cage.hpp"

namespace py = pybind11;
namespace k = ics::kernel;
namespace io = ics::io;
namespace pl = ics::planner;
namespace ce = ics::certify;
namespace pipeline = ics::pipeline;
using namespace pybind11::literals;

namespace {
using Release = py::call_guard<py::gil_scoped_release>;

struct PyScene {
  io::SceneSpec spec;
};
struct PyPlan {
  io::PlanSpec spec;
  py::dict summary;  ///< what the planner said (empty for a loaded plan)
};

io::SceneSpec scene_from_text(const std::string& text) { return io::parse_scene(io::parse_json(text)); }
io::PlanSpec plan_from_text(const std::string& text) { return io::parse_plan(io::parse_json(text)); }

/// The scene in its own frame (translation and a power-of-two scale), as `ics maxics` computes.
k::Scene local_scene(const io::SceneSpec& s, double* scale, double tolerance = k::kDefaultOverlapTolerance) {
  const pl::PlanFrame frame = pl::PlanFrame::of_scene(s);
  *scale = frame.scale();
  return pl::checked_local_scene(s, frame, tolerance);
}

/// The tool's --tolerance (relative to the diameter), checked as it checks it.
double checked_tolerance(double t) {
  if (!(t >= 0 && t < 1e-2)) throw io::InputError("tolerance", "must be a number in [0, 0.01), got " + std::to_string(t));
  return t;
}

k::Vec2 direction(const std::pair<double, double>& d) {
  if (!std::isfinite(d.first) || !std::isfinite(d.second) || (d.first == 0 && d.second == 0))
    throw io::InputError("direction", "must be finite and non-zero");
  return {d.first, d.second};
}

py::dict end_dict(const k::HoleEnd& e) {
  py::dict d("kind"_a = k::to_string(e.kind), "theta"_a = e.theta);
  if (e.i >= 0) d["pair"] = py::make_tuple(e.i, e.j);
  py::list cs;
  for (const auto& c : e.contacts) {
    py::dict cd("disc"_a = c.disc);
    cd[c.vertex ? "vertex" : "edge"] = c.index;
    cs.append(cd);
  }
  if (!e.contacts.empty()) d["contacts"] = cs;
  return d;
}

py::dict cage_dict(const k::CompleteCage& c) {
  return py::dict("caged"_a = c.caged(), "status"_a = k::to_string(c.status), "reason"_a = k::to_string(c.reason),
                  "message"_a = c.message, "interval"_a = py::make_tuple(c.lo, c.hi), "whole_circle"_a = c.whole_circle,
                  "lower"_a = end_dict(c.lower), "upper"_a = end_dict(c.upper), "margin"_a = c.margin);
}

py::dict max_ics(const PyScene& s, int disc, std::pair<double, double> dir_in, bool exact, int digits,
                 const std::string& criterion, double tolerance) {
  if (disc < 0 || disc > 2) throw io::InputError("disc", "must be 0, 1 or 2");
  checked_tolerance(tolerance);
  const k::Vec2 dir = direction(dir_in);
  if (criterion != "ics" && criterion != "complete") throw io::InputError("criterion", "must be 'ics' or 'complete'");
  if (exact) {
    if (digits < 1 || digits > 1000) throw io::InputError("digits", "must be 1 to 1000");
    // The direction's shortest round-trip decimal (as Python's repr writes it), read exactly as
    // `ics maxics --exact --dir` reads it: the module and the tool given the same doubles decide
    // the same rational direction. (17 significant digits, as before, is another rational, and
    // the values differed from the tool's at ~1e-17.)
    auto text = [](double v) {
      char buf[32];
      const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
      return std::string(buf, end);
    };
    ce::ExactMaxIcs r;
    {
      py::gil_scoped_release release;
      const io::Number dx = io::parse_number(text(dir.x()), "direction"), dy = io::parse_number(text(dir.y()), "direction");
      r = criterion == "complete" ? ce::exact_complete_max_ics(s.spec, disc, dx, dy, digits)
                                  : ce::exact_max_ics(s.spec, disc, dx, dy, digits);
    }
    if (criterion == "complete") {
      // As `ics maxics --criterion complete --exact --json`: the pair of an opening, the width of
      // a width event, the edges of a squeeze located exactly.
      py::dict event("kind"_a = r.event);
      if (r.event != "squeeze") event["pair"] = py::make_tuple(r.i, r.j);
      if (std::isfinite(r.width)) event["width"] = r.width;
      if (r.squeeze_edges.size() == 3)
        event["edges"] = py::make_tuple(r.squeeze_edges[0], r.squeeze_edges[1], r.squeeze_edges[2]);
      return py::dict("value"_a = r.value, "lo"_a = r.lo, "hi"_a = r.hi, "event"_a = event, "criterion"_a = "complete",
                      "arithmetic"_a = "exact", "decided_by"_a = ce::to_string(r.decided_by));
    }
    py::dict event("kind"_a = r.event == "immobilized" ? "immobilized" : "crossing",
                   "source"_a = k::canonical_source(r.event));
    if (r.i >= 0) event["pair"] = py::make_tuple(r.i, r.j), event["edge"] = r.edge, event["vertex"] = r.vertex;
    return py::dict("value"_a = r.value, "lo"_a = r.lo, "hi"_a = r.hi, "event"_a = event, "arithmetic"_a = "exact",
                    "decided_by"_a = ce::to_string(r.decided_by));
  }
  double scale = 1;
  const k::Scene local = local_scene(s.spec, &scale, tolerance);
  if (criterion == "complete") {
    k::CompleteMaxIcs r;
    {
      py::gil_scoped_release release;
      k::CompleteMotionOptions mo;  // as `ics maxics --criterion complete --tolerance`
      mo.cage.contact_tolerance = std::max(tolerance, 1e-12);
      r = k::max_ics_complete(local, disc, dir, mo);
    }
    if (r.status != k::MaxIcsStatus::Ok) throw io::InputError("discs", r.message);
    py::dict event("kind"_a = k::to_string(r.event.kind), "theta"_a = r.event.theta, "description"_a = r.message);
    if (r.event.i >= 0) event["pair"] = py::make_tuple(r.event.i, r.event.j);
    return py::dict("value"_a = r.max_ics * scale, "event"_a = event, "criterion"_a = "complete",
                    "arithmetic"_a = "double");
  }
  k::KernelOptions ko;
  ko.overlap_tolerance = tolerance;
  const k::MaxIcsResult r = k::max_ics(local, disc, dir, ko);
  if (r.status != k::MaxIcsStatus::Ok) throw io::InputError("discs", r.message);
  py::dict event("kind"_a = r.event.kind == k::CageEvent::Kind::Crossing ? "crossing" : "immobilized",
                 "source"_a = k::canonical_source(r.event.source), "theta"_a = r.event.theta);
  if (r.event.kind == k::CageEvent::Kind::Crossing) event["pair"] = py::make_tuple(r.event.condition.i, r.event.condition.j);
  return py::dict("value"_a = r.max_ics * scale, "event"_a = event, "criterion"_a = "ics", "arithmetic"_a = "double");
}

/// theta samples over [-pi, pi), the contact curve and the twelve critical curves (NaN where a
/// curve is vertical or off its branch), in the scene's units.
py::dict curves(const PyScene& s, int disc, std::pair<double, double> dir_in, int samples) {
  if (disc < 0 || disc > 2) throw io::InputError("disc", "must be 0, 1 or 2");
  if (samples < 2 || samples > 10000000) throw io::InputError("samples", "must be 2 to 10^7");
  const k::Vec2 dir = direction(dir_in).normalized();
  double scale = 1;
  const k::Scene local = local_scene(s.spec, &scale);
  std::string why;
  const auto frame = k::make_cage_frame(local, &why);
  if (!frame) throw io::InputError("contact_edges", why);
  const k::CageFamily fam = k::cage_family(*frame, local.discs, disc, dir);
  py::array_t<double> theta(samples), contact(samples), critical({12, samples});
  auto th = theta.mutable_unchecked<1>();
  auto co = contact.mutable_unchecked<1>();
  auto cr = critical.mutable_unchecked<2>();
  for (int i = 0; i < samples; ++i) {
    const double t = -M_PI + 2 * M_PI * i / samples;
    th(i) = t;
    co(i) = k::on_physical_branch(fam, t) ? scale * k::contact_curve(fam, t) : NAN;
    for (int c = 0; c < 12; ++c) {
      const double b = fam.margin[c].b(t);
      cr(c, i) = fam.margin[c].is_vertical() || b == 0 ? NAN : -scale * fam.margin[c].a(t) / b;
    }
  }
  py::list conditions;
  for (const auto& c : fam.condition) conditions.append(py::dict("i"_a = c.i, "j"_a = c.j, "end"_a = c.end));
  return py::dict("theta"_a = theta, "contact"_a = contact, "critical"_a = critical, "conditions"_a = conditions);
}

/// The complete test's options for a tolerance (as `ics caged --tolerance`).
k::CompleteOptions cage_options(double tolerance) {
  k::CompleteOptions o;
  o.contact_tolerance = std::max(checked_tolerance(tolerance), 1e-12);
  return o;
}

py::dict caged(const PyScene& s, double tolerance) {
  const pl::FramedScene scene = pl::framed_scene(s.spec);  // as `ics caged`: in the scene's frame
  const k::CompleteOptions co = cage_options(tolerance);
  k::CompleteCage c;
  {
    py::gil_scoped_release release;
    c = pl::caged(scene, co);
  }
  if (c.status == k::CompleteStatus::InvalidInput) throw io::InputError("scene", c.message);
  if (c.status == k::CompleteStatus::Collides) throw io::InputError("discs", c.message);
  return cage_dict(c);
}

py::dict escape(const PyScene& s, double tolerance) {
  const pl::FramedScene scene = pl::framed_scene(s.spec);
  k::EscapeOptions eo;
  eo.cage = cage_options(tolerance);
  k::EscapePath e;
  {
    py::gil_scoped_release release;
    e = pl::escape_path(scene, eo);
  }
  if (e.status == k::EscapeStatus::InvalidInput) throw io::InputError("scene", e.message);
  if (e.status == k::EscapeStatus::Collides) throw io::InputError("discs", e.message);
  py::array_t<double> path({static_cast<py::ssize_t>(e.path.size()), py::ssize_t(3)});
  auto p = path.mutable_unchecked<2>();
  for (size_t i = 0; i < e.path.size(); ++i) p(i, 0) = e.path[i].x, p(i, 1) = e.path[i].y, p(i, 2) = e.path[i].theta;
  return py::dict("status"_a = k::to_string(e.status), "message"_a = e.message, "path"_a = path,
                  "clearance"_a = e.clearance, "length"_a = e.length, "cage"_a = cage_dict(e.cage));
}

py::list grasps(const PyScene& s, int top) {
  if (top < 1) throw io::InputError("top", "must be at least 1");
  std::vector<k::Vec2> poly;
  for (const auto& p : s.spec.polygon) poly.emplace_back(p[0].value, p[1].value);
  const pl::GraspResult g = pl::select_grasps(poly, s.spec.disc_radius.value, top, pl::Options{});
  if (g.status != pl::Status::Solved) throw io::InputError("polygon", g.message);
  py::list out;
  for (const auto& x : g.grasps)
    out.append(py::dict("edges"_a = x.edges, "at"_a = x.at, "centre"_a = py::make_tuple(x.centre.x(), x.centre.y()),
                        "end_margin"_a = x.end_margin, "translation_step"_a = x.translation_step,
                        "min_translation_step"_a = x.rank_value));
  return out;
}

PyPlan plan(const PyScene& s, const std::vector<std::string>& goal, const std::string& method, int max_moves,
            const std::string& criterion, bool certify) {
  if (goal.size() != 3) throw io::InputError("goal", "expected (x, y, theta)");
  pl::Options o;
  if (method == "paper") o.method = pl::Method::Paper;
  else if (method == "direct") o.method = pl::Method::Direct;
  else throw io::InputError("method", "must be 'paper' or 'direct'");
  if (criterion == "complete") o.criterion = k::Criterion::Complete;
  else if (criterion != "ics") throw io::InputError("criterion", "must be 'ics' or 'complete'");
  if (o.criterion == k::Criterion::Complete && o.method != pl::Method::Direct)
    throw io::InputError("criterion", "the complete criterion plans with the direct method only");
  if (max_moves < 1) throw io::InputError("max_moves", "must be at least 1");
  o.max_moves = max_moves;
  const std::array<io::Number, 3> g{io::parse_number(goal[0], "goal"), io::parse_number(goal[1], "goal"),
                                    io::parse_number(goal[2], "goal")};
  // As `ics plan` does: planned, written, certified as written; under the complete criterion the
  // paper's plan where the complete one is not planned or not certified.
  pipeline::CertifiedPlan c;
  {
    py::gil_scoped_release release;
    pipeline::PipelineOptions po;
    po.certify = certify;
    c = pipeline::plan_certified(s.spec, g, o, po);
  }
  const pl::PlanResult& r = c.result;
  if (r.status != pl::Status::Solved) throw io::InputError("goal", std::string(pl::to_string(r.status)) + ": " + r.message);
  PyPlan p{pl::to_plan_spec(r, s.spec), {}};
  p.summary = py::dict("moves"_a = r.plan.steps.size(), "captured"_a = r.captured,
                       "translation_cycles"_a = r.translation_cycles, "rotation_cycles"_a = r.rotation_cycles,
                       "method"_a = pl::to_string(o.method), "criterion"_a = k::to_string(r.criterion),
                       "plan_seconds"_a = c.plan_seconds,
                       "exact_verdict"_a = certify ? ce::to_string(c.written.report.verdict) : "not checked");
  if (certify) p.summary["certify_seconds"] = c.written.certify_seconds;
  if (!c.written.reason.empty()) p.summary["reason"] = c.written.reason;
  if (c.fallback_from)
    p.summary["fallback_from"] = py::dict("criterion"_a = "complete", "moves"_a = c.fallback_from->moves,
                                          "reason"_a = c.fallback_from->reason);
  return p;
}

py::dict witness_dict(const ce::Witness& w) {
  py::dict d("kind"_a = w.kind, "s"_a = w.s, "disc_position"_a = py::make_tuple(w.disc_x, w.disc_y), "theta"_a = w.theta,
             "amount"_a = w.amount);
  if (w.i >= 0) d["pair"] = py::make_tuple(w.i, w.j), d["edge_end"] = w.end, d["vertex"] = w.vertex;
  if (w.enter) d["enters_at_s"] = *w.enter;
  if (w.leave) d["leaves_at_s"] = *w.leave;
  if (!w.depth.empty()) d["depth_at_least"] = w.depth;
  if (!w.note.empty()) d["note"] = w.note;
  if (!w.path.empty()) d["path"] = w.path;
  return d;
}

/// "" (the plan's own, else the paper's), "ics" or "complete".
std::optional<k::Criterion> criterion_of(const std::string& c) {
  if (c.empty()) return std::nullopt;
  if (c != "ics" && c != "complete") throw io::InputError("criterion", "must be 'ics' or 'complete'");
  return c == "complete" ? k::Criterion::Complete : k::Criterion::Ics;
}

py::dict certify(const PyPlan& p, bool exact_only, const std::string& criterion) {
  ce::CertifyOptions opts;
  opts.exact_only = exact_only;
  opts.criterion = criterion_of(criterion);
  ce::Report rep;
  {
    py::gil_scoped_release release;
    rep = ce::certify_plan(p.spec, opts);
  }
  py::list steps;
  for (const auto& s : rep.steps) {
    py::dict d("index"_a = s.index, "approach"_a = s.approach, "verdict"_a = ce::to_string(s.verdict),
               "min_margin"_a = s.min_margin, "decided_by"_a = ce::to_string(s.decided_by));
    d["witness"] = s.witness ? py::object(witness_dict(*s.witness)) : py::none();
    steps.append(d);
  }
  py::dict out("verdict"_a = ce::to_string(rep.verdict), "criterion"_a = k::to_string(rep.criterion),
               "start"_a = ce::to_string(rep.start), "steps"_a = steps,
               "filtered_steps"_a = rep.filtered_steps, "exact_steps"_a = rep.exact_steps,
               "pose_warnings"_a = rep.pose_warnings);
  out["first_failure"] = rep.first_failure ? py::object(py::int_(*rep.first_failure)) : py::none();
  out["start_witness"] = rep.start_witness ? py::object(witness_dict(*rep.start_witness)) : py::none();
  return out;
}

py::list explain_text(const std::string& text) {
  const io::JsonValue doc = io::parse_json(text);
  const bool is_plan = doc.type == io::JsonValue::Type::Object && doc.find("format");
  std::vector<ce::Degeneracy> ds;
  {
    py::gil_scoped_release release;
    ds = is_plan ? ce::explain_plan(io::parse_plan(doc)) : ce::explain_scene(io::parse_scene(doc));
  }
  py::list out;
  for (const auto& d : ds)
    out.append(py::dict("kind"_a = d.kind, "step"_a = d.step < 0 ? py::object(py::none()) : py::object(py::int_(d.step)),
                        "where"_a = d.where, "meaning"_a = d.meaning));
  return out;
}

py::list certify_files(const std::vector<std::string>& paths, int threads, bool exact_only, const std::string& criterion) {
  if (threads < 1) throw io::InputError("threads", "must be at least 1");
  ce::CertifyOptions opts;
  opts.exact_only = exact_only;
  opts.criterion = criterion_of(criterion);
  std::vector<ce::BatchRecord> recs;
  {
    py::gil_scoped_release release;
    recs = ce::certify_files(paths, threads, opts);
  }
  py::list out;
  for (const auto& r : recs) {
    py::dict d("file"_a = r.file, "verdict"_a = r.verdict, "criterion"_a = r.criterion, "steps"_a = r.steps, "seconds"_a = r.seconds,
               "exit_status"_a = r.exit_status);
    d["first_failure"] = r.first_failure ? py::object(py::int_(*r.first_failure)) : py::none();
    if (!r.error.empty()) d["error"] = r.error;
    out.append(d);
  }
  return out;
}
}  // namespace

PYBIND11_MODULE(_ics, m) {
  m.doc() = "ICS: plans and exactly certifies three-disc cages of convex polygons (compiled part)";
  static py::exception<io::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::InputError& e) {
      py::object err = py::reinterpret_borrow<py::object>(input_error.ptr())(e.what());
      err.attr("field") = e.field();
      PyErr_SetObject(input_error.ptr(), err.ptr());
    }
  });
  py::class_<PyScene>(m, "SceneCore")
      .def_static("from_text", [](const std::string& t) { return PyScene{scene_from_text(t)}; })
      .def_static("from_path", [](const std::string& p) { return PyScene{io::load_scene(p)}; })
      .def("to_json", [](const PyScene& s) { return io::scene_to_json(s.spec); })
      .def("max_ics", &max_ics, "disc"_a, "direction"_a, "exact"_a = false, "digits"_a = 30, "criterion"_a = "ics",
           "tolerance"_a = k::kDefaultOverlapTolerance)
      .def("curves", &curves, "disc"_a, "direction"_a, "samples"_a = 721)
      .def("caged", &caged, "tolerance"_a = k::kDefaultOverlapTolerance)
      .def("escape", &escape, "tolerance"_a = k::kDefaultOverlapTolerance)
      .def("grasps", &grasps, "top"_a = 5)
      .def("plan", &plan, "goal"_a, "method"_a = "direct", "max_moves"_a = 20000, "criterion"_a = "ics",
           "certify"_a = true);
  py::class_<PyPlan>(m, "PlanCore")
      .def_static("from_text", [](const std::string& t) { return PyPlan{plan_from_text(t), {}}; })
      .def_static("from_path", [](const std::string& p) { return PyPlan{io::load_plan(p), {}}; })
      .def("to_json", [](const PyPlan& p) { return io::plan_to_json(p.spec) + "\n"; })
      .def_property_readonly("summary", [](const PyPlan& p) { return p.summary; })
      .def_property_readonly("steps", [](const PyPlan& p) { return p.spec.steps.size(); })
      .def("certify", &certify, "exact_only"_a = false, "criterion"_a = "");
  m.def("explain_text", &explain_text, "text"_a);
  m.def("certify_files", &certify_files, "paths"_a, "threads"_a = 1, "exact_only"_a = false, "criterion"_a = "");
  m.attr("version") = ICS_VERSION;
}
