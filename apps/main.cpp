// Entry point of `ics`: parses the command line and maps every failure to one line and a status
// (with --json, also to {"error": {"field", "message"}} on stdout).
#include <CLI/CLI.hpp>
#include <cstring>
#include <iostream>

#include "commands.hpp"
#include "ics/io/error.hpp"

namespace {

/// The field a message names: the InputError's, else a leading "--option:" of a usage message.
std::string field_of(const std::string& message) {
  if (message.rfind("--", 0) == 0) {
    const size_t colon = message.find(':');
    if (colon != std::string::npos && message.find(' ') > colon) return message.substr(0, colon);
  }
  return "";
}

int fail(bool as_json, const std::string& field, const std::string& message, int status) {
  std::cerr << "ics: " << (field.empty() || message.rfind(field, 0) == 0 ? "" : field + ": ") << message << "\n";
  if (as_json) ics::apps::print_json({{"error", {{"field", field}, {"message", message}}}});
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ics: plan and certify three-disc cages of convex polygons (inescapable configuration spaces)"};
  app.set_version_flag("--version", "ics " ICS_VERSION);
  app.require_subcommand(1);
  bool as_json = false;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--json") == 0) as_json = true;
  std::function<int()> action;
  ics::apps::add_kernel_commands(app, action);
  ics::apps::add_planner_commands(app, action);
  ics::apps::add_certify_commands(app, action);
  ics::apps::add_bench_command(app, action);
  ics::apps::add_view_command(app, action);
  ics::apps::add_complete_commands(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::string what = e.what(), field = field_of(what);
    return fail(as_json, field, (field.empty() ? what : what.substr(field.size() + 2)) + " (see ics --help)", 2);
  }
  try {
    return action ? action() : 2;
  } catch (const ics::io::InputError& e) {
    const std::string what = e.what();
    const std::string prefix = e.field().empty() ? "" : e.field() + ": ";
    return fail(as_json, e.field(), what.substr(what.rfind(prefix, 0) == 0 ? prefix.size() : 0), 2);
  } catch (const ics::apps::UsageError& e) {
    const std::string field = field_of(e.what());
    const std::string what = e.what();
    return fail(as_json, field, field.empty() ? what : what.substr(field.size() + 2), 2);
  } catch (const std::bad_alloc&) {
    return fail(as_json, "", "out of memory", 2);
  } catch (const std::exception& e) {
    return fail(as_json, "", std::string("internal error: ") + e.what(), 4);
  }
}
