// Pigeon-inspired optimisation: the basic PIO (paper section 4.1, eqs. (26), (27), ref [36])
// and the improved IPIO (section 4.2, eqs. (28), (29), Algorithm 1).
//
// Iteration layout (Table 1: t1max 12 + t2max 3 = 15): iteration 0 evaluates the
// initial flock; iterations 1..t1 apply the map-and-compass operator to all N pigeons;
// iterations t1+1..t1+t2 apply the landmark operator, which halves the flock each
// time (32 -> 16 -> 8 -> 4). With RunSettings::iterations = I, t2 = min(landmark_iterations, I)
// and t1 = I - t2. Algorithm 1's loops "while t <= t1max" starting at t = 0 would run
// t1max + 1 map-and-compass iterations; we run exactly t1max so the total is the
// paper's 15 ("maximum number of iteration for all algorithms is set to 15").
//
// Fig. 7 shows the IPIO flock up to "t = 20" although 15 iterations are run; we read
// that as a mislabelled panel (or a longer run) and record every iteration actually
// run, 0..I: a fig-7 plot of a Table-1 run shows t = 0..15; a caller that wants a
// t = 20 panel runs I = 20 (then t1 = 17, t2 = 3).
//
// The landmark flock never shrinks below min_landmark_flock (default 2): with one
// pigeon the weighted centre (eq. (27a)) is that pigeon, eq. (27b) cannot move it and every
// further evaluation would re-evaluate the same point. Odd sizes round down.
#pragma once

#include "upwash/optim/optimiser.hpp"

#include <vector>

namespace upwash::optim {

/// Parameters shared by PIO and IPIO.
struct PigeonFlockParams {
  int landmark_iterations = 3;             ///< t2max (Table 1)
  int min_landmark_flock = 2;              ///< the halving stops here (>= 1)
  double initial_velocity_fraction = 0.1;  ///< V(0) ~ U[-f (upper-lower), +f (upper-lower)] per dimension
};

/// Basic PIO: constant map-and-compass factor.
struct PioParams {
  /// lambda of eq. (26a). Table 1 gives 0.4 (listed under SCPIO, i.e. IPIO's lambda0);
  /// the basic PIO uses the same constant so the two differ only by eqs. (28), (29).
  double map_compass_factor = 0.4;
  PigeonFlockParams flock;
};

/// How eq. (29)'s dynamic weight omega = sigma is computed from r = fit / mean fit, the
/// pigeon's fitness over the flock's mean at t - 1 (fit = the cost, made positive by
/// positive_fitness; larger r = worse pigeon).
///
/// The paper prints omega = e^{fit/mean} / (1 + e^{-fit/mean})^{y-1} with y undefined. The
/// same form is the dynamic weight of the chaotic dynamic-weight PSO (CDW-PSO: Chen, Zhou,
/// Liu, Knowledge-Based Systems 2018, doi:10.1016/j.knosys.2017.10.011), whose exponent is the
/// iteration counter; eq. (29) cites "[40]" for it (our copy of the paper has no reference list
/// to confirm [40] is that paper). So the default reads y = t:
/// omega(t-1) = e^{r} / (1 + e^{-r})^{t-1}. Then
/// omega = e^{r} >= 1 at t = 1 and, for a good pigeon (r -> 0), decays like 2^{-(t-1)};
/// a much worse than average pigeon (r >> 1) keeps omega ~ e^{r} > 1. Weights above 1
/// reverse and amplify the step (1 - omega < 0): early on, and for the worst pigeons,
/// eq. (29) explores; as omega -> 0 it turns into the basic PIO step (with Eq29Frame::OwnPosition).
/// This is the "global exploration first, fine search later" the paper describes for IPIO.
///
/// The alternative that keeps omega in (0, 1) as a convex split between position and
/// velocity, the logistic 1 / (1 + e^{-r}) in (0.5, 1), was measured and rejected as the
/// default: it makes eq. (29) a pure contraction towards X_gbest in both translation-invariant
/// frames below, and the flock collapses where it starts. On f(x) = sum(x - 1) over [1, 2]^D
/// (minimum at a corner) its median final best over 101 seeds was worse than uniform random
/// search at equal cost (0.72 vs 0.43 in 4-D, 4.4 vs 4.0 in 14-D; the default: 0 and 3.0);
/// a tuning problem whose optimum lies on the edge of the box would be missed the same way.
enum class Eq29Weight {
  IterationPower,  ///< omega = e^{r} / (1 + e^{-r})^{t-1}, capped at kMaxEq29Weight (default)
  Logistic,        ///< omega = 1 / (1 + e^{-r}), in (0.5, 1) for r >= 0
};

/// Largest omega used: a larger weight only throws the pigeon onto the bounds, and the cap
/// keeps omega X and (1 - omega) V finite.
inline constexpr double kMaxEq29Weight = 1e6;

/// The origin of the coordinates in which eq. (29)'s absolute terms omega X(t-1) and
/// rand sigma X_gbest are taken.
///
/// As printed, eq. (29) is not translation invariant: it depends on where the origin of the
/// parameter space is. (CDW-PSO was benchmarked on functions whose minimum is the origin,
/// where this pull to the origin looks like convergence.) Measured here: in the caller's raw
/// coordinates or a box-centred frame, IPIO's flock collapses onto that origin: it "solves"
/// Rastrigin on [-5.12, 5.12]^D exactly, ends at f(0) = D - 1 on Rosenbrock, and is no better
/// than random search on a sphere whose minimum is not the origin. The default takes the origin at the pigeon's own
/// position X(t-1), which turns eq. (29) into a displacement, the way eq. (26b) is built:
///   X(t) = X(t-1) + (1 - omega) V(t) + rand sigma (X_gbest - X(t-1)).
/// It is translation invariant (tested), keeps the velocity term and the sigma-scaled pull
/// to X_gbest, and is exactly the basic PIO step (eq. (26b)) when omega = 0. Taking the origin
/// at X_gbest instead (X(t) = X_gbest + omega (X(t-1) - X_gbest) + (1 - omega) V(t); the
/// sigma term vanishes) is also invariant; over 101 seeds of the test functions it was
/// better in 4 of 12 function/dimension cases, the own-position frame in 8.
enum class Eq29Frame {
  OwnPosition,  ///< origin at the pigeon's X(t-1) (default)
  GlobalBest,   ///< origin at X_gbest
  BoxCentre,    ///< z = (x - centre) / half-range: origin at the box centre, box = [-1, 1]^D
  Raw,          ///< the caller's coordinates, as printed
};

/// IPIO: sine-chaos lambda (eq. (28)) and the position-velocity update (eq. (29)).
struct IpioParams {
  double lambda0 = 0.4;  ///< lambda(0) of eq. (28) (Table 1)
  double tau_min = 0.4;  ///< Table 1
  double tau_max = 0.6;  ///< Table 1
  Eq29Weight weight = Eq29Weight::IterationPower;
  Eq29Frame frame = Eq29Frame::OwnPosition;
  PigeonFlockParams flock;
};

/// Basic pigeon-inspired optimiser: eq. (26) then the landmark operator eq. (27). X_gbest is the
/// best point evaluated so far; every "rand" of eqs. (26a), (27b), (29) is drawn per dimension.
class PigeonInspired final : public Optimiser {
 public:
  /// A PIO with the given parameters (defaults: Table 1).
  explicit PigeonInspired(PioParams params = {});
  [[nodiscard]] std::string name() const override { return "pio"; }
  /// Runs t1 map-and-compass and t2 landmark iterations after the initial flock.
  [[nodiscard]] Result minimise(const Problem& problem, const RunSettings& settings) const override;

 private:
  PioParams params_;
};

/// Improved pigeon-inspired optimiser (Algorithm 1).
class ImprovedPigeonInspired final : public Optimiser {
 public:
  /// An IPIO with the given parameters (defaults: Table 1 and the readings documented above).
  explicit ImprovedPigeonInspired(IpioParams params = {});
  [[nodiscard]] std::string name() const override { return "ipio"; }
  /// Runs t1 map-and-compass (eqs. (26a), (28), (29)) and t2 landmark (eq. (27)) iterations.
  [[nodiscard]] Result minimise(const Problem& problem, const RunSettings& settings) const override;

 private:
  IpioParams params_;
};

/// Eq. (28): lambda(t) = tau(t) sin(pi lambda(t-1)), tau(t) = tau_max - t (tau_max - tau_min) / t_max,
/// for t = 1..t_max. Element [t-1] is lambda(t). IPIO uses t_max = t1 (the map-and-compass
/// iterations, the only ones that use lambda), so tau sweeps the whole [tau_min, tau_max].
[[nodiscard]] std::vector<double> sine_chaos_map_compass_factors(double lambda0, double tau_min, double tau_max,
                                                                 int t_max);

/// Flock size after one landmark halving: max(min_flock, previous / 2), never above previous.
[[nodiscard]] int landmark_flock_size(int previous, int min_flock);

/// Fitness made strictly positive for the 1/fit weights of eqs. (27), (29): the values
/// themselves if every finite value is > 0 (the paper's J is), otherwise shifted so
/// the best finite value maps to a small positive number. Non-finite stays +inf.
[[nodiscard]] std::vector<double> positive_fitness(const std::vector<double>& fitness);

/// Eq. (27a): centre of the pigeons weighted by 1 / fit (via positive_fitness); pigeons with
/// non-finite fitness get no weight. If none is finite, the plain mean. positions non-empty.
[[nodiscard]] Point landmark_centre(const std::vector<Point>& positions, const std::vector<double>& fitness);

/// Eq. (29)'s omega = sigma for one pigeon: r = fit / mean fit of the flock at t - 1
/// (after positive_fitness), t = the map-and-compass iteration being computed (>= 1).
/// Always finite and in [0, kMaxEq29Weight].
[[nodiscard]] double eq29_weight(Eq29Weight form, double relative_fitness, int t);

}  // namespace upwash::optim
