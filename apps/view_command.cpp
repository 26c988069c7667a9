// `ics view`: the self-contained HTML viewer of a plan, with its exact verdicts.
#include <cstdio>

#include "commands.hpp"
#include "ics/certify/certify.hpp"
#include "ics/io/error.hpp"
#include "ics/io/plan_io.hpp"
#include "ics/view/viewer.hpp"

namespace ics::apps {

namespace {
/// PLAN.json -> PLAN.html beside it.
std::string default_output(const std::string& plan) {
  const size_t slash = plan.find_last_of('/');
  const size_t dot = plan.find_last_of('.');
  const std::string stem = dot != std::string::npos && (slash == std::string::npos || dot > slash) ? plan.substr(0, dot) : plan;
  return stem + ".html";
}

int run_view(const std::string& path, std::string out, const std::string& report, bool no_certify, bool force) {
  const io::PlanSpec plan = io::load_plan(path);
  if (out.empty()) {
    if (path == "-") throw UsageError("-o: give the output file when the plan comes from standard input");
    out = default_output(path);
  }
  std::optional<view::VerdictInfo> verdicts;
  if (!report.empty()) {
    verdicts = view::verdict_info_from_json(io::read_file(report), plan.steps.size(), report);
  } else if (!no_certify) {
    verdicts = view::verdict_info(certify::certify_plan(plan));
  }
  const std::string title = "ics plan viewer: " + (path == "-" ? std::string("standard input") : path);
  std::vector<std::string> inputs{path};
  if (!report.empty()) inputs.push_back(report);
  write_output(out, view::plan_viewer_html(plan, verdicts, title), force, inputs);
  if (out != "-")
    std::printf("wrote %s: %zu steps%s\n", out.c_str(), plan.steps.size(),
                verdicts ? (", exact verdict " + verdicts->verdict).c_str() : " (not certified)");
  return 0;
}
}  // namespace

void add_view_command(CLI::App& app, std::function<int()>& action) {
  struct Opts {
    std::string plan, out, report;
    bool no_certify = false, force = false;
  };
  auto o = std::make_shared<Opts>();
  auto* v = app.add_subcommand("view", "write a self-contained HTML viewer of a plan (no network needed)");
  v->add_option("plan", o->plan, "plan file (\"-\": standard input)")->required();
  v->add_option("-o,--output", o->out, "the HTML file (default: the plan's name with .html)");
  v->add_option("--report", o->report, "colour the steps from this `ics certify --json` report instead of certifying");
  v->add_flag("--no-certify", o->no_certify, "do not run the certifier (steps are not coloured)");
  v->add_flag("--force", o->force, "replace the output file when it exists");
  v->callback([o, &action] { action = [o] { return run_view(o->plan, o->out, o->report, o->no_certify, o->force); }; });
}

}  // namespace ics::apps
