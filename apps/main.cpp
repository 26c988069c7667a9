// Entry point of `ics`: parses the command line and maps every failure to one line and a status.
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
#include "ics/io/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ics: plan and certify three-disc cages of convex polygons (inescapable configuration spaces)"};
  app.require_subcommand(1);
  std::function<int()> action;
  ics::apps::add_kernel_commands(app, action);
  ics::apps::add_planner_commands(app, action);
  ics::apps::add_certify_commands(app, action);
  ics::apps::add_bench_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "ics: " << e.what() << " (see ics --help)\n";
    return 2;
  }
  try {
    return action ? action() : 2;
  } catch (const ics::io::InputError& e) {
    std::cerr << "ics: " << e.what() << "\n";
    return 2;
  } catch (const ics::apps::UsageError& e) {
    std::cerr << "ics: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "ics: out of memory\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ics: internal error: " << e.what() << "\n";
    return 4;
  }
}
