// `ics certify`: exact verdicts for plans, and the same checks in floating point with --fp.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "ics/certify/batch.hpp"
#include "ics/certify/certify.hpp"
#include "ics/io/error.hpp"
#include "ics/io/plan_io.hpp"
#include "ics/kernel/max_ics.hpp"
#include "ics/planner/plan_check.hpp"

namespace ics::apps {
namespace k = ics::kernel;
namespace ce = ics::certify;
using json = nlohmann::ordered_json;

namespace {

json witness_json(const ce::Witness& w) {
  json j{{"kind", w.kind}, {"s", w.s}, {"disc_position", {w.disc_x, w.disc_y}}, {"theta", w.theta}, {"amount", w.amount}};
  if (w.i >= 0) {
    j["pair"] = {w.i, w.j};
    j["edge_end"] = w.end;
    j["vertex"] = w.vertex;
  }
  if (w.enter) j["enters_at_s"] = *w.enter;
  if (w.leave) j["leaves_at_s"] = *w.leave;
  if (!w.depth.empty()) j["depth_at_least"] = w.depth;
  if (w.edge >= 0) j["edge"] = w.edge;
  if (!w.note.empty()) j["note"] = w.note;
  if (!w.path.empty()) j["path"] = w.path;
  return j;
}

}  // namespace

std::string fp_plan_verdict(const io::PlanSpec& plan) {
  return planner::check_plan_fp(plan).caged() ? "certified" : "refuted";
}

namespace {

/// --criterion: unset when not given (the plan's own, else the paper's).
std::optional<k::Criterion> criterion_option(const std::string& name) {
  if (name.empty()) return std::nullopt;
  return name == "complete" ? k::Criterion::Complete : k::Criterion::Ics;
}

int run_certify(const std::string& path, bool as_json, bool fp, bool strict_poses, bool exact_only,
                const std::string& criterion, bool no_paper_first) {
  const io::PlanSpec plan = io::load_plan(path);
  const auto progress = terminal_progress();
  ce::CertifyOptions options;
  options.exact_only = exact_only;
  options.criterion = criterion_option(criterion);
  options.ics_first = !no_paper_first;
  const k::Criterion chosen =
      options.criterion.value_or(plan.criterion == "complete" ? k::Criterion::Complete : k::Criterion::Ics);
  if (no_paper_first && chosen != k::Criterion::Complete)
    throw UsageError("--no-paper-first: only with the complete criterion (--criterion complete, or a plan that names it)");
  if (progress)
    options.progress = [&](size_t done, size_t total) {
      progress("certifying: step " + std::to_string(done) + " of " + std::to_string(total));
    };
  const ce::Report rep = ce::certify_plan(plan, options);
  if (progress) std::fprintf(stderr, "\r%78s\r", "");
  std::vector<std::string> fpv;
  std::string fp_start;
  if (fp) {
    io::PlanSpec checked = plan;  // the floating-point check with the criterion the exact one uses
    checked.criterion = k::to_string(chosen);
    const planner::FpPlanCheck c = planner::check_plan_fp(checked);
    for (const auto& st : c.steps) fpv.push_back(st.caged ? "certified" : "refuted");
    fp_start = c.start_caged ? "certified" : "refuted";
  }
  int fp_differs = 0;
  json steps = json::array();
  for (const auto& s : rep.steps) {
    json j{{"index", s.index}, {"approach", s.approach}, {"verdict", ce::to_string(s.verdict)}};
    j["min_margin"] = std::isfinite(s.min_margin) ? json(s.min_margin) : json(nullptr);
    if (!s.approach) {
      j["min_slack"] = std::isfinite(s.min_slack) ? json(s.min_slack) : json(nullptr);
      j["cells"] = s.cells;
      j["cross_checked"] = s.cross_checked;
      j["decided_by"] = ce::to_string(s.decided_by);
      j["filter_fallback"] = s.filter_fallback;
    }
    if (s.pose_outside_bound) j["pose_outside_bound"] = *s.pose_outside_bound;
    j["witness"] = s.witness ? witness_json(*s.witness) : json(nullptr);
    if (fp) {
      const std::string& v = fpv[s.index];
      j["fp_verdict"] = v;
      const bool exact_ok = ce::caged(s.verdict);
      // An undecided step has no exact answer to disagree with.
      if (s.verdict != ce::Verdict::Undecided && (v == "certified") != exact_ok) ++fp_differs;
    }
    steps.push_back(j);
  }
  int status = ce::exit_status(rep.verdict);
  const bool poses_fail = strict_poses && !rep.pose_warnings.empty();
  if (poses_fail) status = 1;
  if (as_json) {
    json j{{"verdict", ce::to_string(rep.verdict)},
           {"criterion", k::to_string(rep.criterion)},
           {"first_failure", rep.first_failure ? json(*rep.first_failure) : json(nullptr)},
           {"start", ce::to_string(rep.start)}};
    if (rep.start_witness) j["start_witness"] = witness_json(*rep.start_witness);
    if (!rep.note.empty()) j["note"] = rep.note;
    j["pose_warnings"] = json::array();
    for (int k : rep.pose_warnings)
      j["pose_warnings"].push_back({{"step", k}, {"outside_by_at_most", *rep.steps[k].pose_outside_bound},
                                    {"message", "the recorded object_pose is outside the exact cage after the step"}});
    if (strict_poses) j["strict_poses"] = poses_fail ? "failed" : "passed";
    j["arithmetic"] = rep.criterion == k::Criterion::Complete && !rep.by_paper_certifier
                          ? "certificates on boxes of (theta, s): interval filter (CGAL::Interval_nt), then MPFI at 128 and 512 bits"
                      : rep.exact_only ? "exact (CORE::Expr, CGAL exact kernel, MPFI)"
                                       : "interval filter (CGAL::Interval_nt), then exact (CORE::Expr, CGAL exact kernel, MPFI)";
    if (rep.criterion == k::Criterion::Complete && !rep.by_paper_certifier) j["boxes"] = rep.boxes;
    j["filter"] = {{"exact_only", rep.exact_only},
                   {"filtered_steps", rep.filtered_steps},
                   {"exact_steps", rep.exact_steps},
                   {"fallbacks", rep.filter_fallbacks}};
    if (fp) {
      j["fp_start"] = fp_start;
      j["fp_disagreements"] = fp_differs;
    }
    j["steps"] = steps;
    print_json(j);
    return status;
  }
  std::printf("%s: %s", path.c_str(), ce::to_string(rep.verdict));
  if (rep.criterion == k::Criterion::Complete) std::printf(" (complete criterion)");
  if (rep.first_failure) std::printf(" (first failure at step %d)", *rep.first_failure);
  std::printf(" -- %zu steps, start %s\n", rep.steps.size(), ce::to_string(rep.start));
  auto undecided = [&](size_t at) {  // a step of the complete walk after its first failure
    const auto& w = rep.steps[at].witness;
    return w && w->kind == "unproven" && w->note == "after an earlier failure" && !fp;
  };
  for (size_t at = 0; at < rep.steps.size(); ++at) {
    const auto& s = rep.steps[at];
    if (s.verdict == ce::Verdict::Certified && !(fp && fpv[s.index] == "refuted")) continue;
    if (undecided(at)) {
      // One line for the run of steps the walk did not decide.
      size_t last = at;
      while (last + 1 < rep.steps.size() && undecided(last + 1)) ++last;
      if (last > at) {
        std::printf("  steps %d to %d: %s (not decided: after an earlier failure)\n", s.index, rep.steps[last].index,
                    ce::to_string(s.verdict));
        at = last;
        continue;
      }
    }
    std::printf("  step %d: %s", s.index, ce::to_string(s.verdict));
    if (s.witness && s.witness->enter && s.witness->leave)
      std::printf(" (disc %d overlaps the object for s from [%s, %s] to [%s, %s], by at least %s near edge %d)",
                  plan.steps[s.index].disc, (*s.witness->enter)[0].c_str(), (*s.witness->enter)[1].c_str(),
                  (*s.witness->leave)[0].c_str(), (*s.witness->leave)[1].c_str(), s.witness->depth.c_str(),
                  s.witness->edge);
    else if (s.witness && s.witness->kind == "escape")
      std::printf(" (escapes at s = %.9g: the hole opens between discs %d and %d at theta = %.9g, apart by %.3g%s)",
                  s.witness->s, s.witness->i, s.witness->j, s.witness->theta, s.witness->amount,
                  s.witness->path.empty() ? "" : "; escape path in --json");
    else if (s.witness && s.witness->kind == "unproven" && s.witness->note != "after an earlier failure")
      std::printf(" (unproven at s = %s, disc %d at (%.9g, %.9g), the hole followed at theta = %.6g: %s)",
                  ce::fraction_text(s.witness->s).c_str(), plan.steps[s.index].disc, s.witness->disc_x, s.witness->disc_y, s.witness->theta,
                  s.witness->note.c_str());
    else if (s.witness && !s.witness->note.empty())
      std::printf(" (%s at s = %s: %s)", s.witness->kind.c_str(), ce::fraction_text(s.witness->s).c_str(),
                  s.witness->note.c_str());
    else if (s.witness)
      std::printf(" (%s at s = %s, disc at (%.9g, %.9g), theta = %.6g, by %.3g)", s.witness->kind.c_str(),
                  ce::fraction_text(s.witness->s).c_str(), s.witness->disc_x, s.witness->disc_y, s.witness->theta, s.witness->amount);
    if (fp) std::printf(" [floating point: %s]", fpv[s.index].c_str());
    std::printf("\n");
  }
  if (fp) std::printf("floating point disagrees with exact on %d step(s)\n", fp_differs);
  if (rep.start_witness && !ce::caged(rep.start) && rep.criterion == k::Criterion::Complete)
    std::printf("  start: %s: %s\n", rep.start_witness->kind.c_str(), rep.start_witness->note.c_str());
  if (!rep.note.empty()) std::printf("%s\n", rep.note.c_str());
  // The box certificates' tally whenever they decided steps (a note, such as a triangle's proof
  // or the paper's certificate for the leading steps, does not make it the paper's filter line).
  if (rep.criterion == k::Criterion::Complete && !rep.by_paper_certifier)
    std::printf("interval filter decided %d caged step(s); MPFI needed on %d\n", rep.filtered_steps, rep.exact_steps);
  else if (rep.exact_only)
    std::printf("exact path on all %d caged step(s) (--exact-only)\n", rep.exact_steps);
  else
    std::printf("filter decided %d of %d caged step(s); exact path on %d (the filter could not decide or found a "
                "violation)\n",
                rep.filtered_steps, rep.filtered_steps + rep.exact_steps, rep.filter_fallbacks);
  for (int k : rep.pose_warnings)
    std::printf("%s: step %d: the recorded object_pose is outside the exact cage after the step (by at most %.3g)\n",
                poses_fail ? "error" : "warning", k, *rep.steps[k].pose_outside_bound);
  if (poses_fail) std::printf("--strict-poses: %zu recorded pose(s) outside the cage\n", rep.pose_warnings.size());
  return status;
}

}  // namespace

namespace {
/// Many plans: one JSON Lines record per plan on stdout, in input order; the worst exit status.
int run_certify_batch(const std::vector<std::string>& paths, int threads, bool exact_only, const std::string& criterion,
                      bool no_paper_first) {
  ce::CertifyOptions options;
  options.exact_only = exact_only;
  options.criterion = criterion_option(criterion);
  options.ics_first = !no_paper_first;  // plans checked with the paper's criterion do not use it
  if (no_paper_first && criterion == "ics")
    throw UsageError("--no-paper-first: only with the complete criterion (--criterion complete, or plans that name it)");
  const auto records = ce::certify_files(paths, threads, options, [](const ce::BatchRecord& r) {
    json j{{"version", ICS_VERSION}, {"file", r.file}, {"verdict", r.verdict}};
    if (!r.criterion.empty()) j["criterion"] = r.criterion;
    j["first_failure"] = r.first_failure ? json(*r.first_failure) : json(nullptr);
    j["steps"] = r.steps;
    j["seconds"] = r.seconds;
    if (!r.error.empty()) j["error"] = r.error;
    j["exit_status"] = r.exit_status;
    std::printf("%s\n", j.dump().c_str());
    std::fflush(stdout);
  });
  return ce::batch_exit_status(records);
}

int run_explain(const std::string& path, bool as_json) {
  const io::JsonValue doc = io::parse_json(io::read_file(path));
  const bool is_plan = doc.type == io::JsonValue::Type::Object && doc.find("format");
  const std::vector<ce::Degeneracy> ds =
      is_plan ? ce::explain_plan(io::parse_plan(doc)) : ce::explain_scene(io::parse_scene(doc));
  if (as_json) {
    json arr = json::array();
    for (const auto& d : ds)
      arr.push_back({{"kind", d.kind}, {"step", d.step < 0 ? json(nullptr) : json(d.step)}, {"where", d.where}, {"meaning", d.meaning}});
    print_json(json{{"input", is_plan ? "plan" : "scene"}, {"degeneracies", arr}, {"arithmetic", "exact"}});
    return 0;
  }
  if (ds.empty()) std::printf("%s: no degeneracy (decided exactly)\n", path.c_str());
  for (const auto& d : ds) {
    if (d.step >= 0) std::printf("step %d: ", d.step);
    std::printf("%s: %s\n    meaning: %s\n", d.kind.c_str(), d.where.c_str(), d.meaning.c_str());
  }
  return 0;
}
}  // namespace

void add_certify_commands(CLI::App& app, std::function<int()>& action) {
  struct Opts {
    std::string plan;
    std::vector<std::string> plans;
    bool json = false, fp = false, strict_poses = false, exact_only = false, no_paper_first = false;
    int jobs = 1;
    std::string criterion;
  };
  auto o = std::make_shared<Opts>();
  auto* c = app.add_subcommand("certify", "decide exactly whether a plan keeps the object caged at every instant");
  c->add_option("plan", o->plans, "plan file(s) (ics-plan/1); several: one JSON Lines record per plan")->required();
  c->add_option("-j,--jobs", o->jobs, "with several plans: certify N at a time, on N threads (default 1)")
      ->check(CLI::Range(1, 256));
  c->add_flag("--json", o->json, "print one JSON object");
  c->add_option("--criterion", o->criterion,
                "ics: the paper's (contact segments enclose the slice); complete: can the object get away at all "
                "(default: the one the plan names, else ics)")
      ->check(CLI::IsMember({"ics", "complete"}));
  c->add_flag("--fp", o->fp, "also make the checks in floating point and report where they differ");
  c->add_flag("--strict-poses", o->strict_poses, "fail (exit 1) when a recorded object_pose is outside the exact cage");
  c->add_flag("--exact-only", o->exact_only,
              "decide every step on the exact path (no interval filter first): the reference, and slower");
  c->add_flag("--no-paper-first", o->no_paper_first,
              "complete criterion: decide every step with its own certificates, without trying the paper's exact "
              "certifier first (an ICS cage is a complete cage): for checking them, and slower");
  c->footer("Exit status: 0 certified, 3 critical (caged with zero margin), 1 refuted (or, with --strict-poses, a "
            "recorded pose outside the cage), 4 undecided (the complete criterion only: neither a cage nor an escape "
            "could be proven), 2 invalid input; with several plans the worst of them (invalid, refuted, undecided, "
            "critical, certified).");
  c->callback([o, &action] {
    action = [o] {
      if (o->plans.size() == 1)
        return run_certify(o->plans[0], o->json, o->fp, o->strict_poses, o->exact_only, o->criterion,
                           o->no_paper_first);
      if (o->fp || o->strict_poses) throw UsageError("--fp and --strict-poses: with one plan only");
      return run_certify_batch(o->plans, o->jobs, o->exact_only, o->criterion, o->no_paper_first);
    };
  });

  auto* x = app.add_subcommand("explain", "report, exactly, every degeneracy of a scene or a plan");
  x->add_option("input", o->plan, "scene or plan file")->required();
  x->add_flag("--json", o->json, "print one JSON object");
  x->callback([o, &action] { action = [o] { return run_explain(o->plan, o->json); }; });
}

}  // namespace ics::apps
