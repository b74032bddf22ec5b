// The controller registry: each kind of extremum seeking controller registers its word (the
// scenario's `controller:` value and the key of its parameters), its parameter table and its
// factory once, in controllers.cpp. A new controller touches common/esc and that registration only.
#pragma once

#include "upwash/esc/extremum_seeker.hpp"
#include "upwash/params/table.hpp"

#include <any>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <typeindex>
#include <vector>

namespace upwash::esc {

/// Parameter tables of the ESC's settings (the scenario's keys; see docs/PARAMETERS.md).
const params::Table<Dither>& dither_table();
const params::Table<NewtonRaphsonParams>& newton_raphson_table();
const params::Table<ClassicEkfParams>& classic_ekf_table();
const params::Table<PerturbationParams>& perturbation_table();
const params::Table<QuadraticSeekerParams>& quadratic_seeker_table();
/// The envelope's keys (its lengths accept spans); x_m is not a key: it is the follower's start x.
const params::Table<EnvelopeLimits>& envelope_table();

/// One kind of controller.
struct ControllerType {
  std::string word;             ///< "nr": the `controller:` value and the key of its parameters
  std::string title;            ///< what it is, for help and the key lists
  std::type_index params_type;  ///< the type of its parameters
  std::function<std::any()> defaults;
  /// Reads its parameters (held in the std::any) from `source`.
  std::function<void(std::any&, params::Source&, const params::Context&)> read;
  /// Its parameters as "{key: value, ...}".
  std::function<std::string(const std::any&)> inline_yaml;
  /// Its rows with the default values.
  std::function<std::vector<params::RowInfo>()> describe;
  /// The controller flying these parameters (see make_newton_raphson).
  std::function<std::unique_ptr<ExtremumSeeker>(const std::any&, const EnvelopeLimits&, double dt_s)> make;
  /// Its dither, or none for a controller without one.
  std::function<std::optional<Dither>(const std::any&)> dither;
};

/// Every registered controller, in registration order (the first is the default).
const std::vector<ControllerType>& controller_types();

/// The registered controller called `word`. Throws std::invalid_argument
/// "unknown value 'WORD' (valid: nr, classic, perturbation, qls)".
const ControllerType& controller_type(std::string_view word);

/// A ControllerType for parameters P read by `table` and flown by `make`.
template <class P>
ControllerType register_controller(std::string word, std::string title, const params::Table<P>& table,
                                   std::unique_ptr<ExtremumSeeker> (*make)(const P&, const EnvelopeLimits&, double)) {
  const params::Table<P>* t = &table;
  return ControllerType{
      std::move(word),
      std::move(title),
      std::type_index(typeid(P)),
      [] { return std::any(P{}); },
      [t](std::any& p, params::Source& s, const params::Context& c) { t->read(std::any_cast<P&>(p), s, c); },
      [t](const std::any& p) { return t->inline_yaml(std::any_cast<const P&>(p)); },
      [t] { return t->describe(P{}); },
      [make](const std::any& p, const EnvelopeLimits& env, double dt_s) {
        return make(std::any_cast<const P&>(p), env, dt_s);
      },
      [](const std::any& p) -> std::optional<Dither> {
        if constexpr (requires(const P& q) { q.dither; })
          return std::any_cast<const P&>(p).dither;
        else
          return std::nullopt;
      }};
}

/// A follower's controller: which registered controller flies, and the parameters of every one
/// (a scenario may tune them all and a comparison flies each in turn).
class ControllerSettings {
 public:
  /// Every controller at its defaults; the first registered chosen.
  ControllerSettings();
  /// The chosen controller's word ("nr").
  const std::string& chosen() const { return controller_types()[chosen_].word; }
  /// Choose by word; throws std::invalid_argument as controller_type() does.
  void choose(std::string_view word);
  /// Choose the controller whose parameters are P.
  template <class P>
  void choose() {
    chosen_ = index_of(typeid(P));
  }
  /// Whether the chosen controller's parameters are P.
  template <class P>
  bool chosen_is() const {
    return controller_types()[chosen_].params_type == std::type_index(typeid(P));
  }
  /// The parameters of the controller whose parameters are P.
  template <class P>
  P& params() {
    return std::any_cast<P&>(params_[index_of(typeid(P))]);
  }
  template <class P>
  const P& params() const {
    return std::any_cast<const P&>(params_[index_of(typeid(P))]);
  }
  /// The parameters of registered controller `i` (controller_types() order), type-erased.
  std::any& params_at(std::size_t i) { return params_.at(i); }
  const std::any& params_at(std::size_t i) const { return params_.at(i); }
  /// The chosen controller's dither, or none.
  std::optional<Dither> dither() const { return controller_types()[chosen_].dither(params_[chosen_]); }
  /// The chosen controller with its parameters; invalid parameters throw std::invalid_argument.
  std::unique_ptr<ExtremumSeeker> make(const EnvelopeLimits& env, double dt_s) const;

 private:
  static std::size_t index_of(const std::type_info& type);
  std::size_t chosen_ = 0;
  std::vector<std::any> params_;  // one per registered controller, in registration order
};

}  // namespace upwash::esc
