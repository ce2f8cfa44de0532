// The double reference's own sensitivity (issue 17): a twin of the reference whose
// continuous state is perturbed after every step by a seeded, uniform +-1 LSB of the Q
// format the generated code stores each state word in, and how far (as a rotation) the
// twin's attitude moves from the unperturbed reference's. It tells a reader whether a
// fixed-minus-double difference is the implementation's or the problem's conditioning: a
// fixed-point step can never be expected to follow the reference closer than the
// reference follows itself under its own storage's rounding.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "backtoback/configuration_catalog.hpp"
#include "backtoback/verify_result.hpp"
#include "model/estimators/attitude_estimator.hpp"

namespace mpo::verify {

class ReferenceSensitivity {
 public:
  // Seeded from the configuration and log names, so a run is reproducible.
  ReferenceSensitivity(const PreparedConfiguration& p, const std::string& log_name);

  void init(const SensorCounts& first);
  // Steps the twin, measures it against the unperturbed reference's attitude after this
  // sample, then perturbs it for the next.
  void step(const SensorCounts& counts, const Quat& reference_attitude);
  ReferenceSensitivityStats stats() const;

 private:
  void perturb();

  AttitudeEstimator twin_;
  std::vector<double> lsb_;   // one LSB of each continuous state word, in its SI unit
  std::mt19937_64 random_;    // fully specified by the standard: the same draws everywhere
  std::vector<double> delta_;
  double max_deg_ = 0, sum_squares_ = 0;
  std::size_t count_ = 0;
  double seconds_ = 0;
};

// The seed of a run's perturbations: FNV-1a 64 of "<configuration>/<log>".
std::uint64_t sensitivity_seed(const std::string& configuration, const std::string& log);

}  // namespace mpo::verify
