// mpo tune: Ipopt over a configuration's continuous parameters (issue 6), minimizing a
// metric of the double reference or of the generated step (--on) on logs with truth; the
// scores it reports (--score-on) from either; optionally K-fold cross-validated; writes the
// tuned configuration as TOML that `mpo generate --config` takes as it is.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "config_choice.hpp"
#include "log_source.hpp"
#include "tuning/cross_validation.hpp"
#include "tuning/ipopt_tuner.hpp"
#include "tuning/tuned_config_file.hpp"

namespace mpo::cli {

namespace {

using namespace mpo::tuning;

struct TuneArgs {
  ConfigChoice config;
  std::vector<std::string> logs, validate;
  std::string dir;
  std::string metric = "total";
  std::string on = "reference", score_on;  // score_on empty: the same as on
  std::vector<std::string> params;
  TunerOptions options;
  int threads = 2;
  int folds = 0;
  std::string out, name;
};

std::vector<Log> load_logs(const std::vector<std::string>& paths, double rate) {
  std::vector<Log> logs;
  for (const std::string& p : paths) {
    LogRequest request;
    request.spec = p;
    request.sample_rate_hz = rate;
    logs.push_back(load_log(request));
  }
  return logs;
}

// An objective on `logs` that scores `subject`.
std::unique_ptr<TuningObjective> objective_on(const std::vector<Log>& logs, const EstimatorConfig& config, Metric metric,
                                              int threads, Subject subject) {
  auto objective = std::make_unique<TuningObjective>(logs, config, metric, threads);
  if (subject == Subject::generated) objective->score_generated_step(std::string(MPO_SOURCE_DIR) + "/codegen/mathfn/data");
  return objective;
}

std::vector<Log> subset(const std::vector<Log>& logs, const std::vector<size_t>& indices) {
  std::vector<Log> out;
  for (size_t i : indices) out.push_back(logs[i]);
  return out;
}

void print_scores(const std::string& title, const std::vector<LogScore>& scores) {
  std::cout << title << " (BROAD RMSE, deg: total / heading / inclination; metric)\n" << std::fixed << std::setprecision(2);
  double sum = 0.0;
  for (const LogScore& s : scores) {
    std::cout << "  " << std::left << std::setw(48) << s.log << std::right << std::setw(6) << s.total << " / "
              << std::setw(5) << s.heading << " / " << std::setw(5) << s.inclination << "   " << std::setw(6) << s.metric
              << "\n";
    sum += s.metric;
  }
  std::cout << "  mean metric " << sum / static_cast<double>(scores.size()) << "\n";
}

// BROAD's trial names say whether the trial is disturbed; other logs count as undisturbed.
void print_group_means(const std::vector<LogScore>& scores) {
  double und = 0, dis = 0;
  int nu = 0, nd = 0;
  for (const LogScore& s : scores) {
    const bool disturbed = s.log.find("_disturbed") != std::string::npos;
    (disturbed ? dis : und) += s.total;
    ++(disturbed ? nd : nu);
  }
  std::cout << std::fixed << std::setprecision(2) << "  mean total RMSE: undisturbed " << (nu ? und / nu : 0.0) << " deg ("
            << nu << " logs), disturbed " << (nd ? dis / nd : 0.0) << " deg (" << nd << " logs)\n";
}

void print_result(const TuningResult& r, const std::vector<TunableParameter>& params) {
  std::cout << std::setprecision(4) << "tuned in " << std::fixed << std::setprecision(1) << r.seconds << " s: objective "
            << std::setprecision(3) << r.initial_value << " -> " << r.value << " deg\n";
  for (size_t s = 0; s < r.starts.size(); ++s)
    std::cout << "  start " << s << ": " << r.starts[s].start_value << " -> " << r.starts[s].best_value << " deg, "
              << r.starts[s].evaluations << " runs, Ipopt " << r.starts[s].ipopt_status << "\n";
  for (size_t i = 0; i < params.size(); ++i)
    std::cout << "  " << std::left << std::setw(28) << params[i].key << std::right << std::setprecision(6)
              << std::defaultfloat << r.values[i] << "\n";
}

std::string header(const TuneArgs& args, const TuningResult& r, const std::vector<std::string>& logs) {
  std::ostringstream h;
  h << "# Written by `mpo tune` (issue 6) from " << args.config.config_path << args.config.preset << ": Ipopt over "
    << r.values.size() << " parameters, metric '" << args.metric << "' of the "
    << (args.on == "generated" ? "generated step" : "double reference") << ", mean over "
    << logs.size() << " logs,\n# " << args.options.starts << " starts x " << args.options.max_iterations
    << " iterations, finite-difference step " << args.options.step << "; objective " << std::fixed
    << std::setprecision(3) << r.initial_value << " -> " << r.value << " deg in " << std::setprecision(0) << r.seconds
    << " s.\n# Logs:";
  for (const std::string& l : logs) h << " " << std::filesystem::path(l).filename().string();
  h << "\n# Regenerate the tuning with the same command; do not edit the tuned keys by hand.\n\n";
  return h.str();
}

void cross_validate(const TuneArgs& args, const EstimatorConfig& config, const std::vector<TunableParameter>& params,
                    const std::vector<Log>& logs, Metric metric, Subject on, Subject score_on) {
  std::vector<LogScore> held_out(logs.size());
  const auto folds = make_folds(logs.size(), args.folds);
  for (size_t f = 0; f < folds.size(); ++f) {
    std::cout << "fold " << f + 1 << " of " << folds.size() << ": tuning on " << folds[f].tune.size() << " logs\n";
    const auto objective = objective_on(subset(logs, folds[f].tune), config, metric, args.threads, on);
    const TuningResult r = tune(config, params, *objective, args.options);
    print_result(r, params);
    const auto check = objective_on(subset(logs, folds[f].validate), config, metric, args.threads, score_on);
    const std::vector<LogScore> s = check->scores(r.config);
    for (size_t k = 0; k < s.size(); ++k) held_out[folds[f].validate[k]] = s[k];
  }
  print_scores(std::string("cross-validation, each log scored by the tuning that did not see it, ") +
                   (score_on == Subject::generated ? "generated step" : "double reference"),
               held_out);
  print_group_means(held_out);
}

void execute(const TuneArgs& args) {
  const EstimatorConfig config = args.config.load();
  std::vector<std::string> paths = args.logs;
  if (!args.dir.empty())
    for (const std::string& p : broad_trial_paths(args.dir)) paths.push_back(p);
  if (paths.empty()) throw std::runtime_error("mpo tune: give --logs or --dir");
  const Metric metric = parse_metric(args.metric);
  const std::vector<TunableParameter> params =
      args.params.empty() ? default_parameters(config) : select_parameters(config, args.params);
  TuneArgs run = args;
  run.options.progress = &std::cout;
  const std::vector<Log> logs = load_logs(paths, config.sample_rate_hz);
  const Subject on = parse_subject(args.on);
  const Subject score_on = args.score_on.empty() ? on : parse_subject(args.score_on);
  if (args.folds > 0) cross_validate(run, config, params, logs, metric, on, score_on);

  const auto objective = objective_on(logs, config, metric, args.threads, on);
  // Scoring what is tuned needs no second objective (nor the logs quantized again).
  const auto separate = score_on == on ? nullptr : objective_on(logs, config, metric, args.threads, score_on);
  const TuningObjective* scored = separate ? separate.get() : objective.get();
  print_scores("before, on the tuning logs", scored->scores(config));
  const TuningResult r = tune(config, params, *objective, run.options);
  print_result(r, params);
  const std::vector<LogScore> after = scored->scores(r.config);
  print_scores(std::string("after, on the tuning logs, ") + to_string(score_on), after);
  print_group_means(after);
  if (!args.validate.empty()) {
    const auto check = objective_on(load_logs(args.validate, config.sample_rate_hz), config, metric, args.threads, score_on);
    print_scores("before, on the validation logs", check->scores(config));
    print_scores("after, on the validation logs", check->scores(r.config));
  }
  if (!args.out.empty()) {
    const std::string name = args.name.empty() ? std::filesystem::path(args.out).stem().string() : args.name;
    write_tuned_config(args.out, tuned_config_text(config.source, name, params, r.values, header(args, r, paths)));
    std::cout << "wrote " << args.out << "\n";
  }
}

}  // namespace

void add_tune_command(CLI::App& app) {
  auto args = std::make_shared<TuneArgs>();
  CLI::App* cmd = app.add_subcommand("tune", "Ipopt tuning of a configuration's continuous parameters on logs with truth");
  args->config.add_options(*cmd);
  cmd->add_option("--logs", args->logs, "logs to tune on (CSV or BROAD .hdf5)");
  cmd->add_option("--dir", args->dir, "also every BROAD .hdf5 trial of this folder");
  cmd->add_option("--validate", args->validate, "logs to report on, not tuned on");
  cmd->add_option("--metric", args->metric, "total (BROAD total RMSE), heading, inclination, sd or mean")
      ->capture_default_str();
  cmd->add_option("--on", args->on, "what is tuned: reference (the double reference) or generated (the generated step's bit-true model)")
      ->check(CLI::IsMember({"reference", "generated"}))
      ->capture_default_str();
  cmd->add_option("--score-on", args->score_on, "what the reported scores run: reference or generated (default: as --on)")
      ->check(CLI::IsMember({"reference", "generated"}));
  cmd->add_option("--params", args->params, "parameters to tune (default: the model's usual set)")->delimiter(',');
  cmd->add_option("--starts", args->options.starts, "starting points")->capture_default_str();
  cmd->add_option("--max-iter", args->options.max_iterations, "Ipopt iterations per start")->capture_default_str();
  cmd->add_option("--step", args->options.step, "finite-difference step in the unit box")->capture_default_str();
  cmd->add_option("--threads", args->threads, "logs run in parallel")->capture_default_str();
  cmd->add_option("--cv", args->folds, "K-fold cross-validation first (0: none)")->capture_default_str();
  cmd->add_option("--out", args->out, "write the tuned configuration here (TOML)");
  cmd->add_option("--name", args->name, "its name (default: the file's stem)");
  cmd->callback([args] { execute(*args); });
}

}  // namespace mpo::cli
