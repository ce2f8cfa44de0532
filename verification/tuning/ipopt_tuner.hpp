// `mpo tune`'s search (issue 6): Ipopt (interior point, limited-memory BFGS Hessian) over
// the chosen parameters' coordinates u in [0, 1]^n, minimizing the objective. The metric
// is a simulation, not a formula, so the gradient is by central finite differences of
// step h in u (one-sided at a bound), 2n runs per gradient; the gates make it piecewise
// smooth, so h is not tiny. Several starting points: the configuration's own values, then
// points of a Halton sequence in the box; the best point ever evaluated wins (Ipopt may
// stop on a kink before converging; its status is reported, not hidden).
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "tuning/tunable_parameters.hpp"
#include "tuning/tuning_objective.hpp"

namespace mpo::tuning {

struct TunerOptions {
  int starts = 3;          // starting points (the first is the configuration's values)
  int max_iterations = 25; // per start
  double step = 0.01;      // finite-difference step in u
  std::ostream* progress = nullptr;  // one line per Ipopt iteration, when set
};

struct StartResult {
  std::vector<double> start, best;  // in u
  double start_value = 0, best_value = 0;
  int evaluations = 0;
  std::string ipopt_status;
};

struct TuningResult {
  EstimatorConfig config;          // the best configuration found
  std::vector<double> values;      // the parameters' best values, file units
  double value = 0;                // its objective
  double initial_value = 0;        // the configuration's own objective
  std::vector<StartResult> starts;
  double seconds = 0;
};

// The configuration with the parameters set from coordinates u.
EstimatorConfig configured(const EstimatorConfig& base, const std::vector<TunableParameter>& params,
                           const std::vector<double>& u);

// The i-th point (i >= 1) of the Halton sequence in [0, 1]^n (bases 2, 3, 5, ...).
std::vector<double> halton_point(int i, int n);

TuningResult tune(const EstimatorConfig& config, const std::vector<TunableParameter>& params,
                  const TuningObjective& objective, const TunerOptions& options);

}  // namespace mpo::tuning
