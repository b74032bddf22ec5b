// The windowed least-squares fit of a local quadratic (see quadratic_fit.hpp).
#include "upwash/esc/quadratic_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace upwash::esc {

Eigen::Vector2d QuadraticModel::gradient_at(const Eigen::Vector2d& p_m) const {
  return gradient + hessian * (p_m - reference_m);
}

Eigen::Matrix2d QuadraticModel::gradient_covariance_at(const Eigen::Vector2d& p_m) const {
  // gradient_at = g + H d is linear in (g1, g2, H11, H12, H22) with this Jacobian.
  const Eigen::Vector2d d = p_m - reference_m;
  Eigen::Matrix<double, 2, 5> J;
  J << 1, 0, d.x(), d.y(), 0,  //
      0, 1, 0, d.x(), d.y();
  return J * covariance * J.transpose();
}

std::pair<double, double> QuadraticModel::least_curvature() const {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(hessian);
  const double lambda = eig.eigenvalues()[0];
  const Eigen::Vector2d v = eig.eigenvectors().col(0);
  // d lambda = v^T dH v = v1^2 dH11 + 2 v1 v2 dH12 + v2^2 dH22.
  const Eigen::Vector3d w(v.x() * v.x(), 2.0 * v.x() * v.y(), v.y() * v.y());
  const double var = w.dot(covariance.bottomRightCorner<3, 3>() * w);
  return {lambda, std::sqrt(std::max(var, 0.0))};
}

Eigen::Vector2d QuadraticModel::stationary_point() const {
  return reference_m - hessian.ldlt().solve(gradient);
}

QuadraticFit::QuadraticFit(const QuadraticFitConfig& config, double dt_s) : config_(config) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) throw std::invalid_argument("QuadraticFit: dt_s must be > 0");
  if (!(config.block_s >= dt_s) || !std::isfinite(config.block_s))
    throw std::invalid_argument("QuadraticFit: block_s must be at least one tick");
  if (!(config.window_s >= 4.0 * config.block_s) || !std::isfinite(config.window_s))
    throw std::invalid_argument("QuadraticFit: window_s must hold at least 4 blocks");
  samples_per_block_ = std::max(1, static_cast<int>(std::lround(config.block_s / dt_s)));
}

void QuadraticFit::reset() {
  open_ = Block{};
  open_n_ = 0;
  blocks_.clear();
}

void QuadraticFit::add(double t_s, const Eigen::Vector2d& position_m, double cost) {
  if (!std::isfinite(t_s) || !position_m.allFinite() || !std::isfinite(cost)) {
    ++rejected_;
    return;
  }
  open_.t_s += t_s;
  open_.cost += cost;
  open_.position_m += position_m;
  if (++open_n_ < samples_per_block_) return;
  const double n = open_n_;
  blocks_.push_back({open_.t_s / n, open_.cost / n, open_.position_m / n});
  open_ = Block{};
  open_n_ = 0;
  while (!blocks_.empty() && blocks_.front().t_s < blocks_.back().t_s - config_.window_s) blocks_.pop_front();
}

Eigen::Vector2d QuadraticFit::oscillation_amplitude_m(double omega_y_rps, double omega_z_rps) const {
  Eigen::Vector2d amplitude = Eigen::Vector2d::Zero();
  if (blocks_.size() < 8) return amplitude;
  const double t0 = blocks_.front().t_s, span = std::max(blocks_.back().t_s - t0, 1e-9);
  for (int axis = 0; axis < 2; ++axis) {
    const double w = axis == 0 ? omega_y_rps : omega_z_rps;
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    for (const Block& b : blocks_) {
      const Eigen::Vector4d phi(1.0, (b.t_s - t0) / span, std::sin(w * b.t_s), std::cos(w * b.t_s));
      A += phi * phi.transpose();
      rhs += phi * b.position_m[axis];
    }
    const Eigen::Vector4d x = A.ldlt().solve(rhs);
    if (x.allFinite()) amplitude[axis] = std::hypot(x[2], x[3]);
  }
  return amplitude;
}

std::optional<QuadraticModel> QuadraticFit::fit() const {
  const int p = config_.drift_term ? 7 : 6;
  const int n = static_cast<int>(blocks_.size());
  if (n < 2 * p) return std::nullopt;
  Eigen::Vector2d ref = Eigen::Vector2d::Zero();
  double t_ref = 0.0, cost_ref = 0.0;
  for (const Block& b : blocks_) {
    ref += b.position_m;
    t_ref += b.t_s;
    cost_ref += b.cost;
  }
  ref /= n;
  t_ref /= n;
  cost_ref /= n;
  double spread2 = 0.0;
  for (const Block& b : blocks_) spread2 += (b.position_m - ref).squaredNorm();
  const double L = std::sqrt(spread2 / n);  // regressors in units of the data's own spread: O(1)
  if (!(L > 0.0)) return std::nullopt;
  const double T = std::max(config_.window_s, 1e-9);

  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(p, p);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(p);
  Eigen::VectorXd phi(p);
  const auto regressor = [&](const Block& b) {
    const Eigen::Vector2d d = (b.position_m - ref) / L;
    phi.head<6>() << 1.0, d.x(), d.y(), 0.5 * d.x() * d.x(), d.x() * d.y(), 0.5 * d.y() * d.y();
    if (p == 7) phi[6] = (b.t_s - t_ref) / T;
  };
  for (const Block& b : blocks_) {
    regressor(b);
    A.selfadjointView<Eigen::Lower>().rankUpdate(phi);
    rhs += phi * (b.cost - cost_ref);
  }
  A = A.selfadjointView<Eigen::Lower>();
  // Refuse a fit the positions do not determine (no dither yet, a path along one line): its
  // parameters would be noise amplified by an ill-conditioned inverse.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A);
  const double lmin = eig.eigenvalues()[0], lmax = eig.eigenvalues()[p - 1];
  if (!(lmin > 1e-9 * lmax)) return std::nullopt;
  const Eigen::MatrixXd A_inv = eig.eigenvectors() * eig.eigenvalues().cwiseInverse().asDiagonal() *
                                eig.eigenvectors().transpose();
  const Eigen::VectorXd theta = A_inv * rhs;
  double rss = 0.0;
  for (const Block& b : blocks_) {
    regressor(b);
    const double r = b.cost - cost_ref - phi.dot(theta);
    rss += r * r;
  }
  const double sigma2 = rss / (n - p);

  QuadraticModel m;
  m.reference_m = ref;
  m.gradient = Eigen::Vector2d(theta[1], theta[2]) / L;
  m.hessian << theta[3], theta[4], theta[4], theta[5];
  m.hessian /= L * L;
  Eigen::Matrix<double, 5, 1> unscale;
  unscale << 1.0 / L, 1.0 / L, 1.0 / (L * L), 1.0 / (L * L), 1.0 / (L * L);
  m.covariance = sigma2 * unscale.asDiagonal() * A_inv.block<5, 5>(1, 1) * unscale.asDiagonal();
  m.residual_std = std::sqrt(sigma2);
  m.blocks = n;
  m.span_s = blocks_.back().t_s - blocks_.front().t_s;
  if (!m.gradient.allFinite() || !m.hessian.allFinite() || !m.covariance.allFinite()) return std::nullopt;
  return m;
}

}  // namespace upwash::esc
