#include "backtoback/reference_sensitivity.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "model/core/angles.hpp"
#include "model/rotations/rotations.hpp"

namespace mpo::verify {

namespace {

using Clock = std::chrono::steady_clock;

// One LSB of every continuous state word, from the formats the generator chose.
std::vector<double> state_lsbs(const PreparedConfiguration& p, const std::vector<std::string>& names) {
  std::vector<double> lsb;
  for (const std::string& name : names) {
    const auto it = p.formats.state_n.find(name);
    if (it == p.formats.state_n.end())
      throw std::runtime_error("configuration " + p.config.name + ": the reference's state '" + name +
                               "' has no state word in the generated step");
    lsb.push_back(std::ldexp(1.0, -it->second));
  }
  return lsb;
}

// Uniform on [-1, 1) from the top 53 bits of one draw (std::uniform_real_distribution's
// algorithm is the library's own; this one is the same on every machine).
double uniform_unit(std::mt19937_64& random) { return std::ldexp(static_cast<double>(random() >> 11), -52) - 1.0; }

}  // namespace

std::uint64_t sensitivity_seed(const std::string& configuration, const std::string& log) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : configuration + "/" + log) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

ReferenceSensitivity::ReferenceSensitivity(const PreparedConfiguration& p, const std::string& log_name)
    : twin_(p.config), lsb_(state_lsbs(p, twin_.continuous_state_names())),
      random_(sensitivity_seed(p.config.name, log_name)), delta_(lsb_.size()) {}

void ReferenceSensitivity::init(const SensorCounts& first) {
  const Clock::time_point t0 = Clock::now();
  twin_.init(first);
  perturb();
  seconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
}

void ReferenceSensitivity::step(const SensorCounts& counts, const Quat& reference_attitude) {
  const Clock::time_point t0 = Clock::now();
  twin_.step(counts);
  const double d = rotation_angle_between(twin_.attitude(), reference_attitude) * kRadToDeg;
  max_deg_ = std::max(max_deg_, d);
  sum_squares_ += d * d;
  ++count_;
  perturb();
  seconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
}

void ReferenceSensitivity::perturb() {
  for (std::size_t i = 0; i < lsb_.size(); ++i) delta_[i] = lsb_[i] * uniform_unit(random_);
  twin_.perturb_continuous_state(delta_);
}

ReferenceSensitivityStats ReferenceSensitivity::stats() const {
  ReferenceSensitivityStats s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.rotation_max_deg = count_ ? max_deg_ : nan;
  s.rotation_rms_deg = count_ ? std::sqrt(sum_squares_ / static_cast<double>(count_)) : nan;
  s.seconds = seconds_;
  return s;
}

}  // namespace mpo::verify
