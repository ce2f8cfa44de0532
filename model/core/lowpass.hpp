// The coefficient of a first-order low-pass y += alpha (x - y) sampled every T: alpha =
// T / (tau + T) (backward Euler of tau y' = x - y), so tau = 0 passes every sample whole
// and alpha stays in (0, 1] for any tau >= 0.
#pragma once

namespace mpo {

inline double lowpass_coefficient(double tau, double T) { return T / (tau + T); }

}  // namespace mpo
