#include "backtoback/verify_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "backtoback/back_to_back.hpp"
#include "backtoback/log_catalog.hpp"
#include "codegen/mathfn/math_data.hpp"
#include "codegen/mathfn/quantize.hpp"
#include "model/log/quantize.hpp"

namespace mpo::verify {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kTargetRateHz = 50.0;  // the ADIS16407 loop; scenario logs at other rates get a suffix

struct Pair {
  std::size_t configuration = 0;  // index into the prepared configurations
  std::size_t log = 0;            // index into the loaded logs
};

// A scenario is simulated once per rate; its name says the rate when it is not 50 Hz.
std::string log_key(const std::string& spec, double rate_hz) {
  std::ostringstream s;
  s << spec << "@" << rate_hz;
  return s.str();
}

class LogSet {
 public:
  LogSet(double max_seconds) : max_seconds_(max_seconds) {}
  // The index of spec as a configuration at rate_hz runs it, loading it the first time;
  // -1 when it is a file at another rate.
  long index_for(const std::string& spec, double rate_hz) {
    const LogKind kind = classify_log(spec);
    const bool is_file = kind == LogKind::broad || kind == LogKind::csv;
    const std::string key = is_file ? spec : log_key(spec, rate_hz);
    auto it = index_.find(key);
    if (it == index_.end()) {
      LoadedLog l = load_log(spec, rate_hz, max_seconds_);
      l.spec = spec;
      if (!is_file && std::abs(rate_hz - kTargetRateHz) > 1e-9) {
        l.info.name += "_" + std::to_string(static_cast<long>(std::lround(rate_hz))) + "hz";
        l.log.name = l.info.name;
      }
      it = index_.emplace(key, logs_.size()).first;
      logs_.push_back(std::move(l));
    }
    const LoadedLog& l = logs_[it->second];
    return rate_matches(l.log, rate_hz) ? static_cast<long>(it->second) : -1;
  }
  std::vector<LoadedLog>& logs() { return logs_; }

 private:
  double max_seconds_;
  std::map<std::string, std::size_t> index_;
  std::vector<LoadedLog> logs_;
};

std::vector<Pair> plan_pairs(const VerifyOptions& o, const std::vector<std::unique_ptr<PreparedConfiguration>>& configs,
                             LogSet& logs) {
  std::vector<Pair> pairs;
  std::map<std::string, bool> used;
  for (std::size_t c = 0; c < configs.size(); ++c) {
    const PreparedConfiguration& p = *configs[c];
    const std::vector<std::string> specs = o.logs.empty() ? default_logs_for(p.config.name, o.broad_dir) : o.logs;
    for (const std::string& spec : specs) {
      const long l = logs.index_for(spec, p.config.sample_rate_hz);
      used[spec] = used[spec] || l >= 0;
      if (l >= 0) pairs.push_back({c, static_cast<std::size_t>(l)});
    }
  }
  for (const auto& [spec, any] : used)
    if (!any)
      throw std::runtime_error("--log " + spec + ": no requested configuration runs at its sample rate (" +
                               "a file log runs with the configurations of its own rate)");
  return pairs;
}

class ProgressReporter {
 public:
  ProgressReporter(const std::function<void(const Progress&)>& sink, std::size_t pairs, std::size_t samples)
      : sink_(sink), start_(Clock::now()) {
    state_.pairs_total = pairs;
    state_.samples_total = samples;
  }
  void samples(std::size_t n, const std::string& current) {
    std::lock_guard<std::mutex> lock(mutex_);
    state_.samples_done += n;
    state_.current = current;
    emit();
  }
  void pair_done() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++state_.pairs_done;
    emit();
  }

 private:
  void emit() {
    if (!sink_) return;
    state_.elapsed_s = std::chrono::duration<double>(Clock::now() - start_).count();
    sink_(state_);
  }
  const std::function<void(const Progress&)>& sink_;
  Clock::time_point start_;
  std::mutex mutex_;
  Progress state_;
};

int worker_count(int requested, std::size_t pairs) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int n = requested > 0 ? requested : cores;
  return std::max(1, std::min<int>(n, static_cast<int>(pairs)));
}

}  // namespace

VerifyRun run_verify(const VerifyOptions& o, const std::function<void(const Progress&)>& progress) {
  const Clock::time_point start = Clock::now();
  const CatalogPaths paths = catalog_paths(o.source_dir);
  ExternalBuildOptions external = o.external;
  if (external.source_dir.empty()) external.source_dir = o.source_dir;
  std::vector<std::unique_ptr<PreparedConfiguration>> configs;
  for (const ConfigurationRequest& r : resolve_configurations(o.configurations, paths))
    configs.push_back(prepare_configuration(r, paths, external));
  LogSet logs(o.max_seconds);
  const std::vector<Pair> pairs = plan_pairs(o, configs, logs);

  const mathfn::QuantizedCoefficients coefficients = mathfn::quantize(mathfn::load_math_function_data(paths.mathfn_dir));
  const mpo_step::math_tables tables{coefficients.sin.table(), coefficients.cos.table(), coefficients.atan.table()};
  std::size_t total_samples = 0;
  for (std::size_t i = 0; i < pairs.size(); ++i) total_samples += logs.logs()[pairs[i].log].log.samples.size();

  VerifyRun run;
  run.runs.resize(pairs.size());
  run.shortened = o.max_seconds > 0;
  ProgressReporter reporter(progress, pairs.size(), total_samples);
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::string error;
  const auto work = [&] {
    for (std::size_t i = next++; i < pairs.size(); i = next++) {
      try {
        const PreparedConfiguration& p = *configs[pairs[i].configuration];
        const LoadedLog& l = logs.logs()[pairs[i].log];
        const QuantizedLog q = quantize(l.log, p.config.sensor);
        const GeneratedStep generated = p.make_generated();  // this pair's own State
        RunInputs in;
        in.log = &l.log;
        in.quantized = &q;
        in.log_kind = l.info.kind;
        in.scenario = l.spec;
        in.tables = &tables;
        in.expectations = o.max_seconds <= 0;
        const std::string current = p.config.name + " on " + l.info.name;
        std::size_t reported = 0;
        in.progress = [&](std::size_t done) { reporter.samples(done - reported, current), reported = done; };
        run.runs[i] = run_back_to_back(p, generated, in);
        reporter.samples(q.inputs.size() - reported, current);
        reporter.pair_done();
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (error.empty()) error = e.what();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < worker_count(o.jobs, pairs.size()); ++t) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  if (!error.empty()) throw std::runtime_error(error);

  for (const auto& p : configs) run.configurations.push_back(p->info);
  for (const LoadedLog& l : logs.logs()) run.logs.push_back(l.info);
  run.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return run;
}

}  // namespace mpo::verify
