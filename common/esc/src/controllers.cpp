// The ESC's parameter tables and the controller registry.
#include "upwash/esc/controllers.hpp"

#include <array>
#include <climits>
#include <stdexcept>

namespace upwash::esc {
namespace {

using params::Bound;
using params::Entries;

/// Words of an on/off switch.
constexpr std::array<params::Word<bool>, 2> kSwitchWords{{{"false", false}, {"true", true}}};

/// R needs one entry for every row or one per difference n = 1..N.
template <class P>
std::string r_size_reason(const P& p, std::size_t n) {
  const int differences = p.filter.differences;
  return n == 1 || n == static_cast<std::size_t>(differences)
             ? ""
             : "expected 1 or " + std::to_string(differences) + " entries (one per difference)";
}

/// The filter's rows, shared by the Newton-Raphson and classic ESC (both hold a filter Config).
template <class P>
std::vector<params::Row<P>> filter_rows(const std::string& state) {
  using R = params::Rows<P>;
  return {
      R::integer(
          "differences", [](auto& p) -> auto& { return p.filter.differences; }, 1, 1000000000,
          "N, delayed differences per EKF measurement (eq. (14))"),
      R::section("dither", &P::dither, dither_table(), "the dither added to the centre"),
      R::vector(
          "s0", [](auto& p) -> auto& { return p.filter.s0; }, Entries::Numbers, "per m, per m^2",
          "initial EKF state " + state),
      R::number(
          "p0", [](auto& p) -> auto& { return p.filter.p0; }, "-", Bound::Positive, "initial covariance P0 = p0 I"),
      R::vector(
          "q_diag", [](auto& p) -> auto& { return p.filter.q_diag; }, Entries::PositiveNumbers, "per tick",
          "process noise Q (diagonal), same order as s0"),
      R::list(
          "r_diag", [](auto& p) -> auto& { return p.filter.r_diag; }, Entries::PositiveNumbers, "Delta C_D^2",
          "measurement noise R: 1 entry (every row) or one per difference", r_size_reason<P>),
  };
}

}  // namespace

const params::Table<Dither>& dither_table() {
  using R = params::Rows<Dither>;
  static const params::Table<Dither> table({
      R::length("amplitude", &Dither::amplitude_m, "dither amplitude (y gets a sin, z a cos)"),
      R::number("omega_y_rps", &Dither::omega_y_rps, "rad/s", Bound::Positive, "dither frequency in y"),
      R::number("omega_z_rps", &Dither::omega_z_rps, "rad/s", Bound::Positive, "dither frequency in z"),
  });
  return table;
}

const params::Table<NewtonRaphsonParams>& newton_raphson_table() {
  using R = params::Rows<NewtonRaphsonParams>;
  static const params::Table<NewtonRaphsonParams> table([] {
    std::vector<params::Row<NewtonRaphsonParams>> rows{
        R::number("gamma", &NewtonRaphsonParams::gamma, "-", Bound::Positive, "Newton step size per tick")};
    for (auto& r : filter_rows<NewtonRaphsonParams>("[g1, g2, H11, H22]")) rows.push_back(std::move(r));
    rows.push_back(
        R::word("guard", &NewtonRaphsonParams::guard, kHessianGuardWords,
                "Newton step on a Hessian estimate near 0 or < 0: saddle-free (|H_ii|) or raw (the paper's)"));
    rows.push_back(R::number("hessian_floor_per_m2", &NewtonRaphsonParams::hessian_floor_per_m2, "per m^2",
                             Bound::Positive, "least |H_ii| the Newton step divides by"));
    return rows;
  }());
  return table;
}

const params::Table<ClassicEkfParams>& classic_ekf_table() {
  using R = params::Rows<ClassicEkfParams>;
  static const params::Table<ClassicEkfParams> table([] {
    std::vector<params::Row<ClassicEkfParams>> rows{
        R::number("gain", &ClassicEkfParams::gain, "m^2/s", Bound::Positive, "integral gain: c -= gain g dt")};
    for (auto& r : filter_rows<ClassicEkfParams>("[g1, g2]")) rows.push_back(std::move(r));
    return rows;
  }());
  return table;
}

const params::Table<PerturbationParams>& perturbation_table() {
  using R = params::Rows<PerturbationParams>;
  static const params::Table<PerturbationParams> table({
      R::number("highpass_rps", &PerturbationParams::highpass_rps, "rad/s", Bound::Positive, "cost high-pass corner"),
      R::number("gain", &PerturbationParams::gain, "m/s", Bound::Positive, "integral gain: c -= gain xi dt"),
      R::section("dither", &PerturbationParams::dither, dither_table(), "the dither added to the centre"),
  });
  return table;
}

const params::Table<QuadraticSeekerParams>& quadratic_seeker_table() {
  using R = params::Rows<QuadraticSeekerParams>;
  using P = QuadraticSeekerParams;
  static const params::Table<P> table({
      R::number(
          "block_s", [](auto& p) -> auto& { return p.fit.block_s; }, "s", Bound::Positive,
          "samples averaged into one block of the fit (estimation rate 1/block_s)"),
      R::number(
          "window_s", [](auto& p) -> auto& { return p.fit.window_s; }, "s", Bound::Positive,
          "the fit uses the blocks of the last window_s"),
      R::word(
          "drift_term", [](auto& p) -> auto& { return p.fit.drift_term; }, kSwitchWords,
          "fit a cost term linear in time (a drifting sensor bias; costs the gradient information of steady motion)"),
      R::number("refit_s", &P::refit_s, "s", Bound::Positive, "a step is planned every refit_s"),
      R::section("dither", &P::dither, dither_table(), "the dither far from the optimum (two frequencies)"),
      R::length("near_amplitude", &P::near_amplitude_m, "dither amplitude once a significant bowl's minimum is near"),
      R::length("near_radius", &P::near_radius_m, "near: the fitted minimum within this of the centre"),
      R::number("amplitude_tau_s", &P::amplitude_tau_s, "s", Bound::Positive,
                "time constant of the dither amplitude's changes"),
      R::length("step_max", &P::step_max_m, "trust radius ceiling: the longest step per refit"),
      R::length("step_min", &P::step_min_m, "trust radius floor"),
      R::number("significance", &P::significance, "-", Bound::Positive,
                "standard deviations a fitted bowl or gradient must clear to be used"),
  });
  return table;
}

const params::Table<EnvelopeLimits>& envelope_table() {
  using R = params::Rows<EnvelopeLimits>;
  static const params::Table<EnvelopeLimits> table({
      R::length("y_min", &EnvelopeLimits::y_min_m, "lateral box, lower edge (default: 0.5b on the start side)"),
      R::length("y_max", &EnvelopeLimits::y_max_m, "lateral box, upper edge (default: 4b on the start side)"),
      R::length("z_min", &EnvelopeLimits::z_min_m, "vertical box, lower edge"),
      R::length("z_max", &EnvelopeLimits::z_max_m, "vertical box, upper edge"),
      R::length("min_separation", &EnvelopeLimits::min_separation_m, "least 3-D distance to the aircraft it follows (and to every other aircraft: checked at load)"),
      R::number("max_rate_mps", &EnvelopeLimits::max_rate_mps, "m/s", Bound::Positive, "command rate cap"),
  });
  return table;
}

// The one registration of every controller: word, title, parameter table, factory.
const std::vector<ControllerType>& controller_types() {
  static const std::vector<ControllerType> types{
      register_controller<NewtonRaphsonParams>("nr", "Newton-Raphson ESC (paper section 3)", newton_raphson_table(),
                                               make_newton_raphson),
      register_controller<ClassicEkfParams>("classic", "classic EKF ESC (paper section 5.3)", classic_ekf_table(),
                                            make_classic_ekf),
      register_controller<PerturbationParams>("perturbation", "perturbation ESC (paper section 5.3)",
                                              perturbation_table(), make_perturbation),
      register_controller<QuadraticSeekerParams>("qls",
                                                 "quadratic peak seeker: windowed least-squares bowl, trust region "
                                                 "(this project's, after Ryan and Speyer)",
                                                 quadratic_seeker_table(), make_quadratic_seeker),
  };
  return types;
}

const ControllerType& controller_type(std::string_view word) {
  std::vector<std::string> words;
  for (const ControllerType& t : controller_types()) {
    if (t.word == word) return t;
    words.push_back(t.word);
  }
  throw std::invalid_argument("unknown value '" + std::string(word) + "' (valid: " + params::join(words) + ")");
}

ControllerSettings::ControllerSettings() {
  for (const ControllerType& t : controller_types()) params_.push_back(t.defaults());
}

void ControllerSettings::choose(std::string_view word) {
  const ControllerType& chosen = controller_type(word);
  chosen_ = static_cast<std::size_t>(&chosen - controller_types().data());
}

std::size_t ControllerSettings::index_of(const std::type_info& type) {
  const auto& types = controller_types();
  for (std::size_t i = 0; i < types.size(); ++i)
    if (types[i].params_type == std::type_index(type)) return i;
  throw std::logic_error(std::string("no registered controller has parameters of type ") + type.name());
}

std::unique_ptr<ExtremumSeeker> ControllerSettings::make(const EnvelopeLimits& env, double dt_s) const {
  return controller_types()[chosen_].make(params_[chosen_], env, dt_s);
}

}  // namespace upwash::esc
