// Magnetic disturbance detection for the vector observation model (issue 6): a sample
// counts for heading only while its norm and dip stay close to a reference field. The
// reference starts at the alignment sample and follows an accepted field slowly; a field
// that stays "disturbed" for longer than mag_hold is taken as the new reference (a bounded
// hold: the heading is not left uncorrected forever when the field has simply changed).
#pragma once

#include "model/config/config.hpp"

namespace mpo {

class FieldReference {
 public:
  FieldReference(const VectorParams& params, double T);
  // norm = |m| (uT), sin_dip = m_down / |m| in the estimated navigation frame.
  void reset(double norm, double sin_dip);
  // No reference yet (no valid magnetometer sample at alignment): the next sample sets it.
  void clear() { set_ = false; }
  // Returns true when this sample may correct heading.
  bool accept(double norm, double sin_dip);
  bool disturbed() const { return disturbed_samples_ > 0; }
  double norm() const { return norm_; }
  double sin_dip() const { return sin_dip_; }

 private:
  double alpha_;
  double norm_gate_, dip_gate_;
  long hold_samples_;
  long disturbed_samples_ = 0;
  bool set_ = false;
  double norm_ = 0.0, sin_dip_ = 0.0;
};

}  // namespace mpo
