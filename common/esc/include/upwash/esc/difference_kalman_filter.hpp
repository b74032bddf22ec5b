// The Kalman filter over delayed differences of the paper's section 3.2 (eqs. (13), (14)), one template
// for both state layouts: [g1, g2, H11, H22] (Newton-Raphson ESC) and [g1, g2] (classic EKF ESC).
//
// State: constant in the deterministic sense (identity transition, eq. (13)) plus process noise Q.
// Measurement at tick k: the last N delayed differences
//   Delta f_{k,n} = f_k - f_{k-n} = row(d_n)^T s + v_n,  d_n = x_k - x_{k-n},  n = 1..N   (eq. (14))
// built from the measured positions (they include the dither and any tracking error).
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace upwash::esc {

/// Regressor of the Newton-Raphson ESC, s = [g1, g2, H11, H22] with g and H at the newest point x_k.
///
/// Sign: expanding f about the current point x_k,
///   f_{k-n} = f_k + g^T (x_{k-n} - x_k) + 1/2 (x_{k-n} - x_k)^T H (x_{k-n} - x_k)
///   =>  f_k - f_{k-n} = g^T d - 1/2 d^T H d,   d = x_k - x_{k-n}.
/// The paper prints +1/2 in eqs. (11), (14); with that row the filter estimates -H and a Newton
/// step on a convex bowl walks uphill. We use -1/2 so the state holds +H.
struct GradientHessianRegressor {
  static constexpr int size = 4;
  /// Measurement row for one delayed difference d [m].
  static Eigen::Matrix<double, 4, 1> row(const Eigen::Vector2d& d_m) {
    return {d_m.x(), d_m.y(), -0.5 * d_m.x() * d_m.x(), -0.5 * d_m.y() * d_m.y()};
  }
};

/// Regressor of the classic EKF ESC, s = [g1, g2]: the curvature term is left to the noise.
struct GradientRegressor {
  static constexpr int size = 2;
  /// Measurement row for one delayed difference d [m].
  static Eigen::Matrix<double, 2, 1> row(const Eigen::Vector2d& d_m) { return d_m; }
};

/// Kalman filter on a constant state observed through the last N delayed differences.
template <class Regressor>
class DifferenceKalmanFilter {
 public:
  static constexpr int kSize = Regressor::size;
  using State = Eigen::Matrix<double, kSize, 1>;
  using Covariance = Eigen::Matrix<double, kSize, kSize>;

  struct Config {
    int differences = 10;      ///< N: delayed differences per measurement
    State s0 = State::Zero();  ///< initial state
    double p0 = 1e-6;          ///< initial covariance P0 = p0 I
    // No default Q, R here: they live with each controller's parameters (NewtonRaphsonParams,
    // ClassicEkfParams), so there is one place to retune them.
    State q_diag = State::Zero();  ///< process noise Q per tick (diagonal)
    std::vector<double> r_diag;    ///< R: one value for every row, or one per difference n = 1..N
  };

  /// Validates the configuration (throws std::invalid_argument) and starts at s0, P0.
  explicit DifferenceKalmanFilter(Config config) : config_(std::move(config)) {
    const auto bad = [](const std::string& what) { throw std::invalid_argument("DifferenceKalmanFilter: " + what); };
    if (config_.differences < 1) bad("differences must be >= 1");
    if (!config_.s0.allFinite()) bad("s0 must be finite");
    if (!(config_.p0 > 0.0) || !std::isfinite(config_.p0)) bad("p0 must be finite and > 0");
    if (!config_.q_diag.allFinite() || (config_.q_diag.array() < 0.0).any()) bad("Q must be finite and >= 0");
    const auto nr = config_.r_diag.size();
    if (nr != 1 && nr != static_cast<std::size_t>(config_.differences))
      bad("R needs 1 or N = " + std::to_string(config_.differences) + " entries, got " + std::to_string(nr));
    for (double r : config_.r_diag)
      if (!(r > 0.0) || !std::isfinite(r)) bad("R entries must be finite and > 0");
    const auto capacity = static_cast<std::size_t>(config_.differences) + 1;
    positions_.resize(capacity);
    costs_.resize(capacity);
    reset();
  }

  /// Back to s0, P0, no samples held; counters kept.
  void reset() {
    s_ = config_.s0;
    P_ = Covariance::Identity() * config_.p0;
    held_ = 0;
    newest_ = 0;
  }

  /// Add one sample, predict (P += Q) and correct with the delayed differences to the samples held
  /// (fewer than N until N+1 are held). A non-finite sample is skipped and counted; a row or an
  /// update that would go non-finite is dropped and counted. Returns whether the state was corrected.
  bool update(const Eigen::Vector2d& position_m, double cost) {
    if (!position_m.allFinite() || !std::isfinite(cost)) {
      ++skipped_samples_;
      return false;
    }
    const std::size_t capacity = positions_.size();
    newest_ = (held_ == 0) ? 0 : (newest_ + 1) % capacity;
    positions_[newest_] = position_m;
    costs_[newest_] = cost;
    if (held_ < capacity) ++held_;
    if (held_ < 2) return false;  // no difference yet

    const State s_before = s_;
    const Covariance p_before = P_;
    P_ += config_.q_diag.asDiagonal();  // identity transition (eq. (13))

    // R is diagonal, so processing the rows one at a time is exactly the batch update of eq. (14)
    // and needs no matrix inverse. Joseph form keeps P symmetric positive semi-definite.
    bool corrected = false;
    for (std::size_t n = 1; n < held_; ++n) {
      const std::size_t older = (newest_ + capacity - n) % capacity;
      const State h = Regressor::row(position_m - positions_[older]);
      const double z = cost - costs_[older];
      if (!h.allFinite() || !std::isfinite(z)) {
        ++rejected_rows_;
        continue;
      }
      const double r = config_.r_diag.size() == 1 ? config_.r_diag[0] : config_.r_diag[n - 1];
      const State ph = P_ * h;
      const double innovation_var = h.dot(ph) + r;
      if (!(innovation_var > 0.0) || !std::isfinite(innovation_var)) {
        ++rejected_rows_;
        continue;
      }
      const State gain = ph / innovation_var;
      s_ += gain * (z - h.dot(s_));
      // Joseph form P = A P A^T + r K K^T with A = I - K h^T, as rank-one updates (P symmetric):
      // A P = P - K ph^T, (A P) A^T = A P - (A P h) K^T with A P h = ph - K (h . ph).
      const State aph = ph - gain * h.dot(ph);
      P_.noalias() -= gain * ph.transpose();
      P_.noalias() -= aph * gain.transpose();
      P_.noalias() += (r * gain) * gain.transpose();
      corrected = true;
    }
    P_ = (0.5 * (P_ + P_.transpose())).eval();  // eval: transpose() aliases P_
    if (!s_.allFinite() || !P_.allFinite()) {   // e.g. a huge but finite cost: undo, never poison the state
      s_ = s_before;
      P_ = p_before;
      ++rejected_updates_;
      return false;
    }
    return corrected;
  }

  /// Current estimate s (layout of the Regressor).
  const State& state() const { return s_; }
  /// Current error covariance P (symmetric, positive semi-definite).
  const Covariance& covariance() const { return P_; }
  /// The configuration as validated.
  const Config& config() const { return config_; }
  /// Samples currently held (at most N + 1).
  int held_samples() const { return static_cast<int>(held_); }
  /// Non-finite samples skipped.
  std::uint64_t skipped_samples() const { return skipped_samples_; }
  /// Measurement rows dropped because the row or its difference was not finite.
  std::uint64_t rejected_rows() const { return rejected_rows_; }
  /// Updates undone because the result went non-finite.
  std::uint64_t rejected_updates() const { return rejected_updates_; }

 private:
  Config config_;
  State s_ = State::Zero();
  Covariance P_ = Covariance::Identity();
  std::vector<Eigen::Vector2d> positions_;  // ring buffer of the last N + 1 samples
  std::vector<double> costs_;
  std::size_t held_ = 0, newest_ = 0;
  std::uint64_t skipped_samples_ = 0, rejected_rows_ = 0, rejected_updates_ = 0;
};

using NewtonRaphsonFilter = DifferenceKalmanFilter<GradientHessianRegressor>;
using GradientFilter = DifferenceKalmanFilter<GradientRegressor>;

}  // namespace upwash::esc
