// mpo verify (issue 4): every configuration compiled into this build on its logs, or any
// generator TOML (issue 17: generated and compiled at run time), the double reference,
// the bit-true model and the generated code side by side; a one-screen
// summary, an optional report (HTML, summary.json, PNG figures), and an exit code that
// is 0 only when every check holds.
#ifdef MPO_HAVE_GENERATED
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <stdexcept>
#include <iostream>
#include <memory>

#include "backtoback/verify_runner.hpp"
#include "commands.hpp"
#include "generator_inputs.hpp"
#include "verify_summary.hpp"

namespace mpo::cli {

namespace {

struct VerifyArgs {
  verify::VerifyOptions options;
  VerifyOutputs outputs;
  std::string thresholds_file;
  bool shortened = false;
  double short_seconds = 20.0;
};

// Progress on a terminal only: CI logs (CI=true, or stderr not a terminal) stay quiet.
bool show_progress() {
  const char* ci = std::getenv("CI");
  return isatty(STDERR_FILENO) && !(ci && std::string(ci) == "true");
}

void print_progress(const verify::Progress& p) {
  static double last = -1.0;
  if (p.elapsed_s - last < 0.25 && p.pairs_done < p.pairs_total) return;
  last = p.elapsed_s;
  std::fprintf(stderr, "\r\033[K[%zu/%zu] %5.1f%% of %zu samples, %.0f s: %s", p.pairs_done, p.pairs_total,
               p.samples_total ? 100.0 * static_cast<double>(p.samples_done) / static_cast<double>(p.samples_total) : 100.0,
               p.samples_total, p.elapsed_s, p.current.c_str());
  if (p.pairs_done == p.pairs_total) std::fprintf(stderr, "\n");
}

void execute(VerifyArgs& args) {
  args.options.source_dir = MPO_SOURCE_DIR;
  if (args.options.broad_dir.empty()) args.options.broad_dir = MPO_BROAD_DIR;
  if (args.shortened) args.options.max_seconds = args.short_seconds;
  args.options.external.generator = project_generator_inputs();
  args.options.external.note = [](const std::string& line) { std::cerr << line << "\n"; };
  // The outputs' folders and the thresholds first: a bad path or file is refused before minutes of work.
  const std::filesystem::path junit(args.outputs.junit_file);
  if (!junit.empty() && junit.has_parent_path() && !std::filesystem::is_directory(junit.parent_path()))
    throw std::runtime_error("--junit " + args.outputs.junit_file + ": the folder " + junit.parent_path().string() +
                             " does not exist");
  const report::Thresholds thresholds =
      report::load_thresholds(args.thresholds_file.empty() ? report::default_thresholds_file()
                                                           : std::filesystem::path(args.thresholds_file));
  std::function<void(const verify::Progress&)> progress;
  if (show_progress()) progress = print_progress;
  const verify::VerifyRun run = verify::run_verify(args.options, progress);
  const std::vector<std::string> failing = report_and_summarize(run, thresholds, args.outputs, std::cout);
  if (failing.empty()) return;
  std::string names;
  for (std::size_t i = 0; i < failing.size() && i < 3; ++i) names += (names.empty() ? "" : "; ") + failing[i];
  if (failing.size() > 3) names += "; ...";
  throw std::runtime_error("verify: " + std::to_string(failing.size()) + " check(s) failed: " + names);
}

}  // namespace

void add_verify_command(CLI::App& app) {
  auto args = std::make_shared<VerifyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "verify", "run the double reference, the bit-true model and the generated code side by side on logs and check them");
  cmd->add_option("--config", args->options.configurations,
                  "configuration: a name compiled into this build, or any generator TOML, generated and compiled when it is "
                  "not (repeatable; default: every compiled-in one)");
  cmd->add_option("--log", args->options.logs,
                  "log: a .csv file, a BROAD .hdf5 file or a scenario name (repeatable; default: the field tests, the edge "
                  "scenarios and the BROAD trials)");
  cmd->add_option("--report", args->outputs.report_dir, "write DIR/index.html, DIR/summary.json and DIR/figures/*.png");
  cmd->add_option("--junit", args->outputs.junit_file,
                  "write JUnit XML to FILE: one test case per check, failures and warnings with their detail");
  cmd->add_option("--thresholds", args->thresholds_file, "pass / warn / fail thresholds (default: verification/report/thresholds.toml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--broad-dir", args->options.broad_dir, "BROAD trials for the default logs (default: ../shared/datasets/broad)");
  cmd->add_flag("--short", args->shortened, "shortened logs (the sanitizer build): the first --short-seconds of each");
  cmd->add_option("--short-seconds", args->short_seconds, "length of the shortened logs in s (default 20)")->check(CLI::PositiveNumber);
  cmd->add_option("--cache-dir", args->options.external.cache_dir,
                  "compiled external configurations (default: $MPO_CACHE_DIR, else $XDG_CACHE_HOME/mpo, else "
                  "$HOME/.cache/mpo)");
  cmd->add_option("--jobs", args->options.jobs, "worker threads (default: the machine's cores)")->check(CLI::NonNegativeNumber);
  cmd->callback([args] { execute(*args); });
}

}  // namespace mpo::cli
#endif  // MPO_HAVE_GENERATED
