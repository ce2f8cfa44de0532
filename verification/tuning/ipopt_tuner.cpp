#include "tuning/ipopt_tuner.hpp"

#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpTNLP.hpp>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <stdexcept>

namespace mpo::tuning {

using Ipopt::Index;
using Ipopt::Number;

EstimatorConfig configured(const EstimatorConfig& base, const std::vector<TunableParameter>& params,
                           const std::vector<double>& u) {
  EstimatorConfig c = base;
  for (size_t i = 0; i < params.size(); ++i) params[i].set(c, params[i].value_at(u[i]));
  return c;
}

std::vector<double> halton_point(int i, int n) {
  static const int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71};
  if (n > static_cast<int>(sizeof primes / sizeof primes[0]))
    throw std::invalid_argument("halton_point: at most 20 dimensions");
  std::vector<double> u(static_cast<size_t>(n));
  for (int d = 0; d < n; ++d) {
    double f = 1.0, r = 0.0;
    for (int k = i; k > 0; k /= primes[d]) {
      f /= primes[d];
      r += f * (k % primes[d]);
    }
    u[static_cast<size_t>(d)] = r;
  }
  return u;
}

namespace {

// The tuning problem for Ipopt: n box-bounded coordinates, no constraints.
class TuningProgram : public Ipopt::TNLP {
 public:
  TuningProgram(const EstimatorConfig& config, const std::vector<TunableParameter>& params,
                const TuningObjective& objective, const TunerOptions& options, std::vector<double> start, int index)
      : config_(config), params_(params), objective_(objective), options_(options), start_(std::move(start)),
        index_(index) {}

  const std::vector<double>& best() const { return best_; }
  double best_value() const { return best_value_; }
  int evaluations() const { return evaluations_; }
  std::string status() const { return status_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = static_cast<Index>(params_.size());
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = 0;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number*, Number*) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = 0.0;
      x_u[i] = 1.0;
    }
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    for (Index i = 0; i < n; ++i) x[i] = start_[static_cast<size_t>(i)];
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = evaluate(std::vector<double>(x, x + n));
    return true;
  }

  // Central differences of step h, one-sided where the step would leave [0, 1].
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    std::vector<double> u(x, x + n);
    for (Index i = 0; i < n; ++i) {
      const double h = options_.step;
      const double hi = std::min(1.0, u[static_cast<size_t>(i)] + h);
      const double lo = std::max(0.0, u[static_cast<size_t>(i)] - h);
      std::vector<double> up = u, down = u;
      up[static_cast<size_t>(i)] = hi;
      down[static_cast<size_t>(i)] = lo;
      grad[i] = (evaluate(up) - evaluate(down)) / (hi - lo);
    }
    return true;
  }

  bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override { return true; }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj_value, Number, Number, Number, Number,
                             Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    if (options_.progress)
      *options_.progress << "  start " << index_ << " iteration " << std::setw(3) << iter << ": objective "
                         << std::fixed << std::setprecision(4) << obj_value << " deg, best " << best_value_
                         << " deg, " << evaluations_ << " runs" << std::endl;
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index, const Number*, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status == Ipopt::SUCCESS                    ? "converged"
              : status == Ipopt::STOP_AT_ACCEPTABLE_POINT ? "acceptable"
              : status == Ipopt::MAXITER_EXCEEDED         ? "iteration limit"
                                                          : "stopped (status " + std::to_string(static_cast<int>(status)) + ")";
  }

 private:
  double evaluate(const std::vector<double>& u) {
    const double v = objective_.value(configured(config_, params_, u));
    ++evaluations_;
    if (v < best_value_) {
      best_value_ = v;
      best_ = u;
    }
    return v;
  }

  const EstimatorConfig& config_;
  const std::vector<TunableParameter>& params_;
  const TuningObjective& objective_;
  const TunerOptions& options_;
  std::vector<double> start_;
  int index_;
  std::vector<double> best_;
  double best_value_ = std::numeric_limits<double>::infinity();
  int evaluations_ = 0;
  std::string status_ = "not run";
};

Ipopt::SmartPtr<Ipopt::IpoptApplication> make_solver(const TunerOptions& options) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetIntegerValue("max_iter", options.max_iterations);
  // The metric is a mean of RMSEs in degrees; 1e-3 deg is far below what separates tunings.
  app->Options()->SetNumericValue("tol", 1e-3);
  app->Options()->SetNumericValue("acceptable_tol", 1e-2);
  app->Options()->SetNumericValue("bound_push", 1e-3);
  if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("mpo tune: Ipopt failed to initialize");
  return app;
}

std::vector<double> starting_point(const EstimatorConfig& config, const std::vector<TunableParameter>& params, int start) {
  if (start == 0) {
    std::vector<double> u;
    for (const TunableParameter& p : params) u.push_back(p.coordinate_of(p.get(config)));
    return u;
  }
  return halton_point(start, static_cast<int>(params.size()));
}

}  // namespace

TuningResult tune(const EstimatorConfig& config, const std::vector<TunableParameter>& params,
                  const TuningObjective& objective, const TunerOptions& options) {
  if (params.empty()) throw std::invalid_argument("mpo tune: no parameters to tune");
  const auto begin = std::chrono::steady_clock::now();
  TuningResult result;
  result.initial_value = objective.value(config);
  result.value = result.initial_value;
  result.config = config;
  std::vector<double> best_u = starting_point(config, params, 0);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> solver = make_solver(options);
  for (int s = 0; s < options.starts; ++s) {
    StartResult r;
    r.start = starting_point(config, params, s);
    Ipopt::SmartPtr<TuningProgram> program = new TuningProgram(config, params, objective, options, r.start, s);
    solver->OptimizeTNLP(program);
    r.best = program->best();
    r.best_value = program->best_value();
    r.start_value = objective.value(configured(config, params, r.start));
    r.evaluations = program->evaluations();
    r.ipopt_status = program->status();
    if (r.best_value < result.value) {
      result.value = r.best_value;
      best_u = r.best;
    }
    result.starts.push_back(r);
  }
  // The configuration's own values stay when no start improved on them (clamped into bounds otherwise).
  if (result.value < result.initial_value) result.config = configured(config, params, best_u);
  for (const TunableParameter& p : params) result.values.push_back(p.get(result.config));
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return result;
}

}  // namespace mpo::tuning
