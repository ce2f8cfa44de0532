#include "codegen/bittrue/fixed_attitude.hpp"

#include <algorithm>
#include <cmath>

#include "model/rotations/rotations.hpp"

namespace mpo::ir {

namespace {

double value_of(const StepGraph& s, const StepFormats& formats, const std::vector<int32_t>& words,
                const std::string& name) {
  const auto& names = s.state_names;
  const std::size_t i = static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  return std::ldexp(static_cast<double>(words.at(i)), -formats.state_n.at(name));
}

}  // namespace

FixedAttitude fixed_attitude(const StepGraph& s, const StepFormats& f, Form form, const std::vector<int32_t>& words) {
  FixedAttitude a;
  if (form == Form::quat) {
    a.q = Quat(value_of(s, f, words, "q1"), value_of(s, f, words, "q2"), value_of(s, f, words, "q3"),
               value_of(s, f, words, "q4"));
    a.q.normalize();
    a.e = euler_from_quat(a.q);
  } else {
    a.e = Euler{value_of(s, f, words, "phi"), value_of(s, f, words, "theta"), value_of(s, f, words, "psi")};
    a.q = quat_from_euler(a.e);
  }
  return a;
}

}  // namespace mpo::ir
