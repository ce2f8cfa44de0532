// The linearization one gain computation sees (DESIGN.md 5.2 item 6: at x(k) and w(k)).
#pragma once

#include <vector>

#include "model/core/types.hpp"

namespace mpo {

struct GainProblem {
  MatX F_d;                  // n x n discrete transition
  MatX G_d;                  // n x w input matrix (w = 3 gyro axes, 6 with bias states)
  VecX Q;                    // per input weight / noise (w entries)
  MatX H;                    // p x n measurement matrix
  std::vector<bool> active;  // per channel; a skipped channel contributes nothing

  // W = G_d Q^(1/2) (DESIGN.md 5.3), so Q_x = W W^T.
  MatX W() const;
  // H with the rows of skipped channels zeroed.
  MatX H_active() const;
};

}  // namespace mpo
