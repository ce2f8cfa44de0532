#include "model/calibration/ellipsoid_fit.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

namespace mpo {

namespace {

using Ipopt::Index;
using Ipopt::Number;

const char* const kWho = "ellipsoid fit";

// The fit runs on (m - center) / scale, so that every unknown is of order one whatever the
// sensor's units and offset. S is unchanged by this change of variables (both m_raw and
// m_cal are scaled alike); b and F map back with the same center and scale.
struct Normalization {
  Vec3 center = Vec3::Zero();
  double scale = 1.0;
};

void check_samples(const std::vector<Vec3>& m, const EllipsoidFitOptions& options) {
  if (m.size() < kMinEllipsoidSamples)
    throw std::invalid_argument(std::string(kWho) + ": " + std::to_string(m.size()) + " samples; need at least " +
                                std::to_string(kMinEllipsoidSamples) + " (offset, soft iron and field: 10 unknowns)");
  for (std::size_t i = 0; i < m.size(); ++i)
    if (!m[i].allFinite())
      throw std::invalid_argument(std::string(kWho) + ": sample " + std::to_string(i) +
                                  " is not a finite number; expected a field in uT");
  if (options.field_ut && !(std::isfinite(*options.field_ut) && *options.field_ut > 0.0))
    throw std::invalid_argument(std::string(kWho) + ": field magnitude " + std::to_string(*options.field_ut) +
                                " uT; expected a finite number > 0");
}

std::vector<Vec3> normalized(const std::vector<Vec3>& m, const OrientationCoverage& coverage, Normalization* n) {
  Vec3 sum = Vec3::Zero();
  for (const Vec3& v : m) sum += v;
  n->center = sum / static_cast<double>(m.size());
  n->scale = coverage.spread_ut;  // > 0: require_coverage has passed
  std::vector<Vec3> out;
  out.reserve(m.size());
  for (const Vec3& v : m) out.push_back((v - n->center) / n->scale);
  return out;
}

// A starting point b, S, F (normalized units).
struct Ellipsoid {
  Vec3 b = Vec3::Zero();
  Mat3 S = Mat3::Identity();
  double F = 1.0;
};

// S = F E^(1/2) for the unit ellipsoid (x - b)^T E (x - b) = 1, so that |S (x - b)| = F on it.
Ellipsoid scaled_to_field(const Vec3& b, const Mat3& E, double field) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(E);
  const Mat3 root = eig.eigenvectors() * eig.eigenvalues().cwiseSqrt().asDiagonal() * eig.eigenvectors().transpose();
  Ellipsoid e;
  e.b = b;
  e.F = field;
  e.S = field * root;
  return e;
}

Ellipsoid sphere_start(double field) {
  return scaled_to_field(Vec3::Zero(), Mat3::Identity(), field);  // the mean, unit RMS radius
}

// Algebraic least squares: x^T A x + g^T x = 1 is linear in the 9 entries of A (symmetric)
// and g. Its center is b = -A^-1 g / 2, and (x - b)^T (A / k) (x - b) = 1 with
// k = 1 + b^T A b. Falls back to the sphere about the mean when A / k is not positive
// definite (noise on a sparse log can give a hyperboloid).
Ellipsoid algebraic_start(const std::vector<Vec3>& x, double field) {
  Eigen::MatrixXd D(static_cast<Eigen::Index>(x.size()), 9);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec3& p = x[i];
    D.row(static_cast<Eigen::Index>(i)) << p.x() * p.x(), p.y() * p.y(), p.z() * p.z(), 2 * p.x() * p.y(),
        2 * p.x() * p.z(), 2 * p.y() * p.z(), p.x(), p.y(), p.z();
  }
  const Eigen::VectorXd c = D.colPivHouseholderQr().solve(Eigen::VectorXd::Ones(D.rows()));
  Mat3 A;
  A << c(0), c(3), c(4), c(3), c(1), c(5), c(4), c(5), c(2);
  const Vec3 g(c(6), c(7), c(8));
  const Vec3 b = -0.5 * A.ldlt().solve(g);
  const double k = 1.0 + b.dot(A * b);
  const Mat3 E = A / k;
  const bool ellipsoid = c.allFinite() && b.allFinite() && k > 0.0 &&
                         Eigen::SelfAdjointEigenSolver<Mat3>(E).eigenvalues().minCoeff() > 0.0;
  return ellipsoid ? scaled_to_field(b, E, field) : sphere_start(field);
}

// Unknowns: b (3) and the lower triangle of L (6, rows in order) with S = L L^T; F is held
// fixed (see fit_ellipsoid for F free). The Cholesky factor keeps S symmetric positive
// definite for any L with a positive diagonal (the bound below), with no constraint.
constexpr int kUnknowns = 9;
constexpr int kLower[6][2] = {{0, 0}, {1, 0}, {1, 1}, {2, 0}, {2, 1}, {2, 2}};
constexpr int kDiagonal[3] = {3, 5, 8};  // indices of L00, L11, L22 in x

Mat3 factor_of(const Number* x) {
  Mat3 L = Mat3::Zero();
  for (int k = 0; k < 6; ++k) L(kLower[k][0], kLower[k][1]) = x[3 + k];
  return L;
}

// Objective 0.5 mean(r_i^2), r_i = |S (x_i - b)| - F (a geometric residual in the field's
// unit, so its RMS says how far the samples are from the calibrated sphere).
class EllipsoidProgram : public Ipopt::TNLP {
 public:
  EllipsoidProgram(const std::vector<Vec3>& x, const Ellipsoid& start) : x_(x), start_(start) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = kUnknowns;
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = 0;  // limited-memory Hessian
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number*, Number*) override {
    std::fill_n(x_l, n, -1e19);  // Ipopt's "no bound"
    std::fill_n(x_u, n, 1e19);
    for (int d : kDiagonal) x_l[d] = 1e-6;  // positive diagonal: S stays SPD
    return true;
  }

  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    const Mat3 L = Eigen::LLT<Mat3>(start_.S).matrixL();
    for (int i = 0; i < 3; ++i) x[i] = start_.b(i);
    for (int k = 0; k < 6; ++k) x[3 + k] = L(kLower[k][0], kLower[k][1]);
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = 0.0;
    const Mat3 L = factor_of(x);
    const Mat3 S = L * L.transpose();
    const Vec3 b(x[0], x[1], x[2]);
    for (const Vec3& p : x_) {
      const double r = (S * (p - b)).norm() - start_.F;
      f += r * r;
    }
    f *= 0.5 / static_cast<double>(x_.size());
    return std::isfinite(f);
  }

  // With d = x_i - b, u = L^T d, v = S d = L u, e = v / |v|, w = L^T e:
  // dr/db = -S e, dr/dL_jk = e_j u_k + d_j w_k (from dv = dL u + L dL^T d).
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    const Mat3 L = factor_of(x);
    const Mat3 S = L * L.transpose();
    const Vec3 b(x[0], x[1], x[2]);
    Eigen::Matrix<double, kUnknowns, 1> sum = Eigen::Matrix<double, kUnknowns, 1>::Zero();
    for (const Vec3& p : x_) {
      const Vec3 d = p - b, u = L.transpose() * d, v = L * u;
      const double norm = v.norm();
      if (!(norm > 0.0)) return false;
      const Vec3 e = v / norm, w = L.transpose() * e;
      const double r = norm - start_.F;
      sum.head<3>() -= r * (S * e);
      for (int k = 0; k < 6; ++k) {
        const int j = kLower[k][0], c = kLower[k][1];
        sum(3 + k) += r * (e(j) * u(c) + d(j) * w(c));
      }
    }
    for (Index i = 0; i < n; ++i) grad[i] = sum(i) / static_cast<double>(x_.size());
    return true;
  }

  bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override { return true; }

  void finalize_solution(Ipopt::SolverReturn status, Index, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solved_ = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
    const Mat3 L = factor_of(x);
    result_.b = Vec3(x[0], x[1], x[2]);
    result_.S = L * L.transpose();
    result_.F = start_.F;
  }

  bool solved() const { return solved_; }
  const Ellipsoid& result() const { return result_; }

 private:
  const std::vector<Vec3>& x_;
  Ellipsoid start_;
  Ellipsoid result_;
  bool solved_ = false;
};

Ipopt::SmartPtr<Ipopt::IpoptApplication> make_solver() {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", 1e-10);
  app->Options()->SetIntegerValue("max_iter", 3000);
  if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("ellipsoid fit: Ipopt failed to initialize");
  return app;
}

// The coverage check passes logs that only just turn; on those (or on a field that is no
// ellipsoid) the solver can fail, and the message then gives the coverage it had.
Ellipsoid solve(const std::vector<Vec3>& x, const Ellipsoid& start, const OrientationCoverage& coverage,
                int* iterations) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> solver = make_solver();
  Ipopt::SmartPtr<EllipsoidProgram> program = new EllipsoidProgram(x, start);
  const Ipopt::ApplicationReturnStatus status = solver->OptimizeTNLP(program);
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = solver->Statistics();
  *iterations = Ipopt::IsValid(stats) ? stats->IterationCount() : 0;
  if (program->solved()) return program->result();
  std::ostringstream os;
  os << std::setprecision(3) << kWho << ": Ipopt did not converge (status " << static_cast<int>(status) << " after "
     << *iterations << " iterations): the samples do not pin an ellipsoid down (spread " << coverage.spread_ut
     << " uT of RMS magnitude " << coverage.rms_norm_ut << " uT, " << coverage.out_of_plane_deg
     << " deg out of plane); turn the sensor through more orientations, away from magnetic disturbances";
  throw std::invalid_argument(os.str());
}

double residual_rms(const std::vector<Vec3>& m, const EllipsoidFit& fit) {
  double sum = 0.0;
  for (const Vec3& v : m) {
    const double r = (fit.soft_iron * (v - fit.offset)).norm() - fit.field_ut;
    sum += r * r;
  }
  return std::sqrt(sum / static_cast<double>(m.size()));
}

// The solver keeps L's diagonal positive, but a bound reached (or rounding) could still give
// a singular S; and a valid but extreme S means the log did not pin the ellipsoid down.
void check_result(const EllipsoidFit& fit) {
  const Vec3 l = Eigen::SelfAdjointEigenSolver<Mat3>(fit.soft_iron).eigenvalues();
  std::ostringstream os;
  os << kWho << ": ";
  if (!fit.soft_iron.allFinite() || !(l.minCoeff() > 0.0) || !(fit.field_ut > 0.0))
    os << "the fitted soft-iron matrix is not positive definite (eigenvalues " << l.transpose() << ")";
  else if (!(fit.condition <= kMaxSoftIronCondition))
    os << "the fitted soft-iron matrix has condition number " << fit.condition << " > " << kMaxSoftIronCondition
       << "; the log does not pin the ellipsoid down (more orientations needed)";
  else if (!(fit.residual_rms_ut <= kMaxRelativeResidual * fit.field_ut))
    os << "residual RMS " << fit.residual_rms_ut << " uT exceeds " << kMaxRelativeResidual << " of the field "
       << fit.field_ut << " uT; the samples are no ellipsoid (a field disturbance, or a bad log?)";
  else
    return;
  throw std::invalid_argument(os.str());
}

}  // namespace

EllipsoidFit fit_ellipsoid(const std::vector<Vec3>& m_raw, const EllipsoidFitOptions& options) {
  check_samples(m_raw, options);
  EllipsoidFit fit;
  fit.coverage = orientation_coverage(m_raw);
  require_coverage(fit.coverage, kWho);
  Normalization n;
  const std::vector<Vec3> x = normalized(m_raw, fit.coverage, &n);
  // With F free, S and F are known only up to a common factor k (k S and k F fit alike,
  // and every residual scales by k, so the minimizer is the same): solve on the unit sphere,
  // then pick k for det S = 1. Held fixed, F leaves Ipopt a problem without constraints.
  const double field = options.field_ut ? *options.field_ut / n.scale : 1.0;
  const Ellipsoid start = options.algebraic_start ? algebraic_start(x, field) : sphere_start(field);
  Ellipsoid e = solve(x, start, fit.coverage, &fit.iterations);
  if (!options.field_ut) {
    const double k = 1.0 / std::cbrt(e.S.determinant());
    e.S *= k;
    e.F *= k;
  }
  fit.offset = n.center + n.scale * e.b;
  fit.soft_iron = 0.5 * (e.S + e.S.transpose());
  fit.field_ut = n.scale * e.F;
  fit.field_given = options.field_ut.has_value();
  fit.residual_rms_ut = residual_rms(m_raw, fit);
  const Vec3 l = Eigen::SelfAdjointEigenSolver<Mat3>(fit.soft_iron).eigenvalues();
  fit.condition = l.maxCoeff() / l.minCoeff();
  check_result(fit);
  return fit;
}

}  // namespace mpo
