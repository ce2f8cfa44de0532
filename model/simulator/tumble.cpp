#include "model/simulator/tumble.hpp"

#include <cmath>

#include "model/rotations/rotations.hpp"

namespace mpo {

Trajectory tumble_trajectory() {
  return [](double t) {
    PoseState s;
    s.q = quat_from_euler(Euler{2.8 * std::sin(0.31 * t), 1.4 * std::sin(0.17 * t + 0.5), 0.23 * t});
    return s;
  };
}

}  // namespace mpo
