// The bit-true model's attitude: its state words as reals, as a quaternion and as Euler
// angles (the Euler form's own states, not a round trip through a quaternion, which is
// ill-conditioned at +-90 deg pitch). Used by the back-to-back runs and by `mpo tune --on
// generated`.
#pragma once

#include <cstdint>
#include <vector>

#include "codegen/qformat/step_formats.hpp"
#include "codegen/step/step_graph.hpp"
#include "model/core/types.hpp"

namespace mpo::ir {

struct FixedAttitude {
  Quat q;
  Euler e;
};

// state_words in s.state_names order (BitTrueEstimator::state_words).
FixedAttitude fixed_attitude(const StepGraph& s, const StepFormats& formats, Form form,
                             const std::vector<int32_t>& state_words);

}  // namespace mpo::ir
