// A windowed least-squares fit of a local quadratic model to the measured cost: the estimator of
// the quadratic peak-seeking ESC (`controller: qls`), after NASA's peak-seeking control for
// autonomous formation flight (Ryan and Speyer), which estimates the gradient and Hessian of a
// local quadratic model of the measured cost instead of differentiating the cost sample by sample.
//
// Why a fit on the cost itself, not the paper's delayed differences (eq. (14)): a difference of
// two 1 kHz samples carries the noise of both while its signal is the cost change over one tick,
// g . v dt ~ 1e-9; at 1 % noise (5e-5 per sample) that is a signal-to-noise ratio of 1e-5 per row.
// Regressing the cost on position over seconds keeps the signal of the whole excursion (the
// dither amplitude times the gradient) against the noise averaged over thousands of samples.
//
// Samples are first averaged into blocks (block_s): the estimation runs at a lower rate (20 Hz at
// the default 50 ms), which divides the work of a refit by the block length and loses nothing of
// a dither of a few rad/s (the block spans 0.1 rad of it). Each block keeps its mean position,
// its mean cost and its mean time. The model is fitted on the last window_s of blocks:
//
//   cost = c0 + g . d + 1/2 d^T H d [+ c_t (t - t_ref)],   d = position - p_ref
//
// with p_ref the window's mean position (so the fit is well conditioned) and full symmetric H
// (H12 included: the wake's bowl is tilted away from the optimum). The optional drift term
// absorbs a slowly drifting sensor bias, but also the gradient information of the centre's own
// steady motion (position along the path is then nearly collinear with time), so it is off unless
// a drift is expected.
//
// Positions are the follower's measured (y, z), not its commands: an autopilot's lag then
// changes only how far the aircraft moved, not which cost belongs to which position, so the
// autopilot needs no place in the measurement model.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <optional>

namespace upwash::esc {

/// How the fit averages and how far back it looks.
struct QuadraticFitConfig {
  double block_s = 0.05;    ///< samples averaged into one block [s]
  double window_s = 8.0;    ///< blocks fitted: those of the last window_s [s] (why 8: quadratic_fit_esc.cpp)
  bool drift_term = false;  ///< fit a cost term linear in time (a drifting sensor bias)
};

/// A fitted local quadratic and how well the data determine it.
struct QuadraticModel {
  Eigen::Vector2d reference_m = Eigen::Vector2d::Zero();  ///< p_ref: the window's mean position [m]
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();     ///< g at p_ref [per m]
  Eigen::Matrix2d hessian = Eigen::Matrix2d::Zero();      ///< H [per m^2]
  /// Covariance of (g1, g2, H11, H12, H22), from the residuals (sigma^2 (Phi^T Phi)^-1).
  Eigen::Matrix<double, 5, 5> covariance = Eigen::Matrix<double, 5, 5>::Zero();
  double residual_std = 0.0;  ///< standard deviation of a block's residual [-]
  int blocks = 0;             ///< blocks fitted
  double span_s = 0.0;        ///< time between the first and the last block [s]

  /// The model's gradient at `p_m`: g + H (p - p_ref).
  [[nodiscard]] Eigen::Vector2d gradient_at(const Eigen::Vector2d& p_m) const;
  /// Covariance of gradient_at(p_m) (first order in the parameters).
  [[nodiscard]] Eigen::Matrix2d gradient_covariance_at(const Eigen::Vector2d& p_m) const;
  /// The smaller eigenvalue of H and its standard deviation (first order, along its eigenvector).
  [[nodiscard]] std::pair<double, double> least_curvature() const;
  /// The stationary point p_ref - H^-1 g (meaningful only where H is positive definite).
  [[nodiscard]] Eigen::Vector2d stationary_point() const;
};

/// The estimator: feed it every accepted sample, ask it for a fit when a step is due.
class QuadraticFit {
 public:
  /// Throws std::invalid_argument unless dt_s > 0, block_s >= dt_s and window_s >= 4 block_s.
  QuadraticFit(const QuadraticFitConfig& config, double dt_s);
  /// Forget every sample.
  void reset();
  /// One sample: position [m] and cost at time t_s. Non-finite values are dropped and counted.
  void add(double t_s, const Eigen::Vector2d& position_m, double cost);
  /// The least-squares fit of the window, or none when the window holds fewer blocks than twice
  /// the parameters, or the positions do not determine them (no excitation, a degenerate path).
  [[nodiscard]] std::optional<QuadraticModel> fit() const;
  /// The amplitude of the positions' oscillation at omega_y_rps in y and omega_z_rps in z over
  /// the window (a least-squares sine and cosine on top of a straight line, so the centre's own
  /// motion does not count) [m]; zero with too few blocks.
  [[nodiscard]] Eigen::Vector2d oscillation_amplitude_m(double omega_y_rps, double omega_z_rps) const;
  /// Blocks currently in the window.
  [[nodiscard]] int blocks() const { return static_cast<int>(blocks_.size()); }
  /// Samples dropped as non-finite.
  [[nodiscard]] std::uint64_t rejected_samples() const { return rejected_; }

 private:
  struct Block {
    double t_s = 0.0, cost = 0.0;
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  };
  QuadraticFitConfig config_;
  int samples_per_block_;
  Block open_;  // sums of the block being filled
  int open_n_ = 0;
  std::deque<Block> blocks_;
  std::uint64_t rejected_ = 0;
};

}  // namespace upwash::esc
