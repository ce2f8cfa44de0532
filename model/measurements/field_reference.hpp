// Magnetic disturbance handling for the vector observation model (issue 6).
// - The norm test (field_norm_band.hpp) decides on the counts whether a sample may correct
//   heading: |m|^2 against the reference field's. A field that stays "disturbed" for longer
//   than mag_hold becomes the new reference (a bounded hold: the heading is not left
//   uncorrected forever when the field has simply changed). Every decision here is on
//   integers, so the reference and the generated step take each one identically.
// - The dip, sin(dip) = m_down / |m| in the estimated navigation frame, depends on the
//   attitude each arithmetic estimates for itself, so it takes no decision: it weighs the
//   heading correction continuously, 1 while |sin_dip - reference| <= mag_dip_gate,
//   falling linearly to 0 at twice the gate. Its reference follows accepted samples with
//   mag_reference_tau and restarts with the norm's.
#pragma once

#include <cstdint>

#include "model/config/config.hpp"
#include "model/measurements/field_norm_band.hpp"

namespace mpo {

class FieldReference {
 public:
  explicit FieldReference(const EstimatorConfig& config);
  const FieldNormBand& band() const { return band_; }
  // norm2 = field_norm2 of the counts; sin_dip in the estimated navigation frame.
  void reset(int64_t norm2, double sin_dip);
  // No reference yet (no valid magnetometer sample at alignment): the next sample sets it.
  void clear() { set_ = false; }
  // Returns true when this sample may correct heading; dip_weight() then says how much.
  bool accept(int64_t norm2, double sin_dip);
  double dip_weight() const { return dip_weight_; }
  bool disturbed() const { return disturbed_samples_ > 0; }
  int64_t norm2() const { return norm2_; }
  double sin_dip() const { return sin_dip_; }

 private:
  FieldNormBand band_;
  double alpha_;
  double dip_gate_;
  long hold_samples_;
  long disturbed_samples_ = 0;
  bool set_ = false;
  int64_t norm2_ = 0;
  double sin_dip_ = 0.0;
  double dip_weight_ = 1.0;
};

// 1 for |d| <= gate, 2 - |d| / gate up to 2 gate, 0 beyond.
double dip_weight(double departure, double gate);

}  // namespace mpo
