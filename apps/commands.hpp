// The subcommands of `ics`: each registers its options and its action on the CLI11 app.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>

#include "ics/io/plan_io.hpp"
#include <string>

namespace ics::apps {

/// A failure that is the user's input: printed as one line, exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Prints a JSON report on stdout with the tool's version first (every --json output goes here).
void print_json(const nlohmann::ordered_json& report);

/// Each subcommand sets `action`; its return value is the exit status.
void add_kernel_commands(CLI::App& app, std::function<int()>& action);

/// Parses "DX,DY" (or "X,Y,THETA" with n = 3) into doubles; UsageError on bad text.
std::vector<double> parse_tuple(const std::string& text, size_t n, const std::string& what);
/// The same, keeping each number's exact text.
std::vector<io::Number> parse_numbers(const std::string& text, size_t n, const std::string& what);

/// Writes text to a file ("-": standard output), creating parent folders; UsageError naming the
/// path on failure. Commands write what the user named through Outputs.
void write_text(const std::string& path, const std::string& text);
/// Creates a folder (and parents); UsageError when it cannot.
void make_dir(const std::string& dir);

}  // namespace ics::apps

namespace ics::apps {
/// MaxICS table of the paper's grasp (printed when `print`), and its two pictures in out_dir.
class Outputs;
nlohmann::ordered_json kernel_demo(double radius, const std::string& out_dir, bool print, Outputs& files);
void add_planner_commands(CLI::App& app, std::function<int()>& action);
void add_certify_commands(CLI::App& app, std::function<int()>& action);
void add_bench_command(CLI::App& app, std::function<int()>& action);
void add_view_command(CLI::App& app, std::function<int()>& action);
void add_complete_commands(CLI::App& app, std::function<int()>& action);
/// The plan's verdict from the floating-point kernel (with its tolerance).
std::string fp_plan_verdict(const io::PlanSpec& plan);

/// The files a command writes, checked all together before the first is written: never one of
/// the inputs, never an existing file unless `force`. "-" is standard output.
class Outputs {
 public:
  Outputs(bool force, std::vector<std::string> inputs) : force_(force), inputs_(std::move(inputs)) {}
  void add(const std::string& path, std::string text);
  /// Throws UsageError for the first target that may not be written.
  void check() const;
  void write() const;

 private:
  bool force_;
  std::vector<std::string> inputs_;
  std::vector<std::pair<std::string, std::string>> files_;
};
/// One output file under the same rules.
void write_output(const std::string& path, const std::string& text, bool force, const std::vector<std::string>& inputs);
/// A command-line check: a finite tolerance in [0, 0.01).
CLI::Validator tolerance_check();
/// A progress line on stderr at most twice a second when stderr is a terminal; empty otherwise.
std::function<void(const std::string&)> terminal_progress();
}  // namespace ics::apps
