// A calibration manoeuvre for the simulator (simulate_along, model/simulator/scenario.hpp):
// the sensor tumbled in place, as one turns a magnetometer by hand before an ellipsoid fit.
#pragma once

#include "model/simulator/trajectory.hpp"

namespace mpo {

// Roll swings through +-160 deg, pitch through +-80 deg and yaw turns steadily, at
// incommensurate rates, so the body sees the field from every side within a few minutes
// (four minutes cover the sphere well). Zero velocity: GPS has no course.
Trajectory tumble_trajectory();

}  // namespace mpo
