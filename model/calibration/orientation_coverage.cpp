#include "model/calibration/orientation_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace mpo {

namespace {

Vec3 mean_of(const std::vector<Vec3>& m) {
  Vec3 sum = Vec3::Zero();
  for (const Vec3& v : m) sum += v;
  return m.empty() ? sum : Vec3(sum / static_cast<double>(m.size()));
}

std::string vector_text(const Vec3& v) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return os.str();
}

}  // namespace

OrientationCoverage orientation_coverage(const std::vector<Vec3>& m) {
  OrientationCoverage c;
  c.samples = m.size();
  if (m.empty()) return c;
  const Vec3 mean = mean_of(m);
  Mat3 scatter = Mat3::Zero();
  double spread2 = 0.0, norm2 = 0.0;
  std::size_t directions = 0;
  for (const Vec3& v : m) {
    const Vec3 d = v - mean;
    spread2 += d.squaredNorm();
    norm2 += v.squaredNorm();
    const double n = d.norm();
    if (!(n > 0.0)) continue;
    scatter += (d / n) * (d / n).transpose();
    ++directions;
  }
  c.spread_ut = std::sqrt(spread2 / static_cast<double>(m.size()));
  c.rms_norm_ut = std::sqrt(norm2 / static_cast<double>(m.size()));
  if (directions == 0) return c;
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(scatter / static_cast<double>(directions));
  const Vec3 l = eig.eigenvalues();  // ascending
  c.plane_normal = eig.eigenvectors().col(0);
  const double in_plane = 0.5 * (l(1) + l(2));
  c.out_of_plane_deg = in_plane > 0.0 ? std::atan(std::sqrt(std::max(l(0), 0.0) / in_plane)) / kDegToRad : 0.0;
  return c;
}

void require_coverage(const OrientationCoverage& c, const std::string& who) {
  std::ostringstream os;
  os << std::setprecision(3);
  // One plane first: a still sensor's noise scatters evenly and passes it, a turn about one
  // axis alone may not pass the spread either, and this says what is missing.
  if (c.spread_ut > 0.0 && !(c.out_of_plane_deg >= kMinOutOfPlaneDeg)) {
    os << who << ": the samples span only " << c.out_of_plane_deg
       << " deg of orientations out of one plane (normal " << vector_text(c.plane_normal)
       << " in the sensor frame), as when the sensor turns about that axis alone (need at least "
       << kMinOutOfPlaneDeg << " deg); need rotations about at least two axes";
    throw std::invalid_argument(os.str());
  }
  if (!(c.spread_ut >= kMinSpreadFraction * c.rms_norm_ut) || !(c.spread_ut > 0.0)) {
    os << who << ": the " << c.samples << " samples spread only " << c.spread_ut << " uT around their mean ("
       << 100.0 * c.spread_ut / c.rms_norm_ut << "% of their RMS magnitude " << c.rms_norm_ut
       << " uT, need at least " << 100.0 * kMinSpreadFraction
       << "%): the sensor hardly turned; need rotations about at least two axes";
    throw std::invalid_argument(os.str());
  }
}

}  // namespace mpo
