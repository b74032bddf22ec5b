// The extremum seeking controllers behind one interface: the paper's three (Newton-Raphson, classic EKF,
// perturbation) and this project's quadratic peak seeker (qls).
// Positions are the follower's (y, z) in the leader's body frame [m]; the cost is
// the measured Delta C_D [-], minimised.
#pragma once

#include "upwash/esc/difference_kalman_filter.hpp"
#include "upwash/esc/quadratic_fit.hpp"
#include "upwash/esc/safety_envelope.hpp"
#include "upwash/params/words.hpp"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace upwash::esc {

using Vec2 = Eigen::Vector2d;

/// One tick's input: where the follower was and the cost it measured there.
struct Sample {
  double t_s = 0.0;
  Vec2 position_m = Vec2::Zero();
  double cost = 0.0;
};

/// What a controller currently believes (for the EscState topic, figures and the fitness J).
struct Estimate {
  Vec2 centre_m = Vec2::Zero();                          ///< estimated optimum, without dither [m]
  Eigen::Vector4d state = Eigen::Vector4d::Zero();       ///< [g1, g2 per m, H11, H22 per m^2]; unused entries 0
  Eigen::Vector4d covariance = Eigen::Vector4d::Zero();  ///< diagonal of the estimator's P, same order; unused 0
  int state_size = 0;  ///< 4 Newton-Raphson and qls (its fitted g, H11, H22), 2 classic EKF, 0 perturbation
};

/// Dither added to the centre: y gets a sin(w_y t), z gets a cos(w_z t).
struct Dither {
  double amplitude_m = 0.003 * 9.144;  ///< 0.003 b
  double omega_y_rps = 30.0;           ///< [rad/s]
  double omega_z_rps = 30.0;           ///< the paper uses 30; 42 makes trace(H) observable (DESIGN.md 6)
  /// Dither offset at time t [m].
  Vec2 at(double t_s) const;
};

/// Which samples a controller uses. A rejected sample is skipped and counted (DESIGN.md 9: invalid
/// data, such as NaN or an out-of-range pose, is rejected and counted); the centre is held and the
/// dither runs on. Non-finite values are always rejected; set the bounds to infinity to accept any
/// finite sample.
struct SampleGate {
  double max_abs_cost = 1.0;         ///< |Delta C_D| above this is a sensor fault (real values ~1e-3) [-]
  double position_margin_m = 9.144;  ///< a position further than this outside the envelope box is a fault [m]
  /// Whether `s` may be used, given the envelope it has to live in.
  bool accepts(const Sample& s, const EnvelopeLimits& env) const;
};

/// What a controller skipped or refused, for the EscState topic and the run summary.
struct SeekerCounters {
  std::uint64_t skipped_samples = 0;    ///< samples rejected by the gate (non-finite, implausible)
  std::uint64_t rejected_rows = 0;      ///< estimator measurement rows dropped as non-finite
  std::uint64_t rejected_updates = 0;   ///< estimator updates or centre steps undone as non-finite
  std::uint64_t envelope_clamped = 0;   ///< commands the envelope changed
  std::uint64_t envelope_rejected = 0;  ///< non-finite requests the envelope replaced by the last command
};

/// How the Newton step treats a Hessian estimate near zero or of the wrong sign.
enum class HessianGuard {
  SaddleFree,  ///< step = -gamma g_i / max(|H_ii|, floor): always downhill (default)
  Raw,         ///< the paper's -gamma g_i / H_ii, only |H_ii| floored to avoid division by zero
};
/// HessianGuard's words in files and on the command line.
inline constexpr std::array<params::Word<HessianGuard>, 2> kHessianGuardWords{
    {{"saddle-free", HessianGuard::SaddleFree}, {"raw", HessianGuard::Raw}}};

/// Paper section 5.2 Newton-Raphson ESC with an EKF on s = [g1, g2, H11, H22].
struct NewtonRaphsonParams {
  double gamma = 4e-4;  ///< Newton step size per tick [-]
  /// The EKF: N delayed differences, s0 (the paper's), P0 = p0 I, Q and R (one value for all rows
  /// or one per difference); this project's default Q, R are set in newton_raphson_esc.cpp.
  NewtonRaphsonFilter::Config filter;
  Dither dither;
  HessianGuard guard = HessianGuard::SaddleFree;
  double hessian_floor_per_m2 = 1e-6;
  SampleGate gate;
  /// Paper values (sections 5.2, 5.3) and this project's default Q, R (see newton_raphson_esc.cpp).
  NewtonRaphsonParams();
};

/// Classic EKF ESC: EKF on the gradient only, centre integrated: c -= gain g dt.
struct ClassicEkfParams {
  double gain = 3e4;              ///< integral gain [m^2/s per unit gradient]
  GradientFilter::Config filter;  ///< the EKF on [g1, g2]; defaults set in classic_ekf_esc.cpp
  Dither dither;
  SampleGate gate;
  /// Paper values (section 5.3) and this project's default Q, R (see classic_ekf_esc.cpp).
  ClassicEkfParams();
};

/// Perturbation ESC: high-pass, demodulate with the dither, integrate: c -= gain xi dt.
struct PerturbationParams {
  double highpass_rps = 5.0;  ///< cost high-pass corner [rad/s]
  double gain = 1e6;          ///< integral gain [m/s per unit demodulated cost]
  Dither dither;
  SampleGate gate;
};

/// Quadratic peak-seeking ESC (`controller: qls`, this project's, after Ryan and Speyer's NASA
/// peak-seeking control): a windowed least-squares fit of a local quadratic to the measured cost
/// (QuadraticFit), refitted every refit_s, and a trust-region step: to the fitted minimum where
/// the fitted bowl is significantly convex, else a bounded step down a significant gradient, else
/// none. Each default's reason is at the code (quadratic_fit_esc.cpp).
struct QuadraticSeekerParams {
  QuadraticFitConfig fit;
  double refit_s = 1.0;  ///< a step is planned every refit_s [s]
  /// Far from the optimum: y gets a sin(w_y t), z a cos(w_z t); two frequencies so that H11, H22
  /// and H12 are all observable. The amplitude is what the aircraft's measured oscillation is held
  /// at (the command is scaled up for the autopilot's attenuation, within half the rate cap); it
  /// shrinks to near_amplitude_m near the optimum.
  Dither dither;
  double near_amplitude_m = 0.025 * 9.144;  ///< dither amplitude once a significant bowl's minimum is near [m]
  double near_radius_m = 0.1 * 9.144;       ///< "near": the fitted minimum lies within this of the centre [m]
  double amplitude_tau_s = 2.0;             ///< time constant of the dither amplitude's changes [s]
  double step_max_m = 0.2 * 9.144;          ///< trust radius ceiling: the longest step per refit [m]
  double step_min_m = 0.005 * 9.144;        ///< trust radius floor [m]
  double significance = 3.0;                ///< standard deviations a bowl or a gradient must clear [-]
  SampleGate gate;
  /// This project's defaults (see quadratic_fit_esc.cpp for why each).
  QuadraticSeekerParams();
};

/// One Newton-Raphson centre displacement [m]: -gamma H^-1 g with H = diag(h_diag), guarded as
/// `guard` says; |H_ii| is never below floor_per_m2.
Vec2 newton_raphson_step(const Vec2& g, const Vec2& h_diag_per_m2, double gamma, HessianGuard guard,
                         double floor_per_m2);

/// One interface, four implementations.
class ExtremumSeeker {
 public:
  virtual ~ExtremumSeeker() = default;
  /// Start again from `start_m` (the centre), with the estimator at its initial state.
  virtual void reset(const Vec2& start_m) = 0;
  /// Consume tick k's sample; return the position command for the next tick (centre + dither),
  /// already passed through the safety envelope. A sample the gate rejects moves nothing but the
  /// dither (on the controller's own clock) and is counted.
  virtual Vec2 step(const Sample& sample) = 0;
  /// Current centre, estimator state and the diagonal of its covariance P.
  virtual Estimate estimate() const = 0;
  /// What was skipped, dropped or clamped since construction.
  virtual SeekerCounters counters() const = 0;
  /// "nr", "classic", "perturbation" or "qls".
  virtual std::string name() const = 0;
};

/// Factories. dt_s: tick length [s]; invalid parameters throw std::invalid_argument. Call
/// reset(start) before the first step. Anti-windup: the internal centre is kept in the envelope's
/// static region and moves no faster than its rate cap, so it never runs ahead of where the
/// aircraft can follow; every command then passes SafetyEnvelope::apply.
std::unique_ptr<ExtremumSeeker> make_newton_raphson(const NewtonRaphsonParams& p, const EnvelopeLimits& env,
                                                    double dt_s);
std::unique_ptr<ExtremumSeeker> make_classic_ekf(const ClassicEkfParams& p, const EnvelopeLimits& env, double dt_s);
std::unique_ptr<ExtremumSeeker> make_perturbation(const PerturbationParams& p, const EnvelopeLimits& env, double dt_s);
std::unique_ptr<ExtremumSeeker> make_quadratic_seeker(const QuadraticSeekerParams& p, const EnvelopeLimits& env,
                                                      double dt_s);

}  // namespace upwash::esc
