#include "upwash/study/study_context.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace upwash::study {
namespace {

/// Margin of a table around the envelope box [spans]: room for a second-order autopilot's
/// overshoot past a clamped command.
constexpr double kTableMargin_b = 0.1;

bool same_aircraft(const aero::AircraftParams& a, const aero::AircraftParams& b) {
  return a.speed_mps == b.speed_mps && a.alpha_rad == b.alpha_rad && a.lift_coefficient == b.lift_coefficient &&
         a.span_m == b.span_m && a.area_m2 == b.area_m2 && a.oswald == b.oswald;
}

/// The |y| interval an envelope box covers [m].
std::pair<double, double> abs_y_range(const esc::EnvelopeLimits& e) {
  if (e.y_min_m >= 0.0) return {e.y_min_m, e.y_max_m};
  if (e.y_max_m <= 0.0) return {-e.y_max_m, -e.y_min_m};
  return {0.0, std::max(-e.y_min_m, e.y_max_m)};
}

}  // namespace

CostSource parse_cost_source(std::string_view name) {
  if (name == "table") return CostSource::Table;
  if (name == "wake") return CostSource::WakeModel;
  throw std::invalid_argument("unknown cost model '" + std::string(name) + "' (valid: table, wake)");
}

std::string_view to_string(CostSource source) { return source == CostSource::Table ? "table" : "wake"; }

StudyContext::StudyContext(const config::Scenario& scenario, CostSource source, double table_step_b)
    : source_(source), scenario_(scenario) {
  if (scenario.followers.empty()) throw std::invalid_argument("study: the scenario has no follower");
  model_ = std::make_shared<const aero::WakeModel>(scenario.wake);
  const aero::AircraftParams& leader = scenario.leaders.front().aircraft;
  const double b = leader.span_m;

  // One optimum search per distinct (x, side, aircraft): each costs ~30 ms.
  for (std::size_t i = 0; i < scenario.followers.size(); ++i) {
    const config::FollowerSpec& f = scenario.followers[i];
    const int side = f.start_m.y() >= 0.0 ? 1 : -1;
    std::size_t same = 0;
    while (same < i && !(scenario.followers[same].start_m.x() == f.start_m.x() &&
                         (scenario.followers[same].start_m.y() >= 0.0 ? 1 : -1) == side &&
                         same_aircraft(scenario.followers[same].aircraft, f.aircraft)))
      ++same;
    optima_.push_back(same < i ? optima_[same] : sim::find_optimum(*model_, leader, f.aircraft, f.start_m.x(), side));
  }
  if (source_ != CostSource::Table) return;

  const double x0 = scenario.followers.front().start_m.x();
  for (const config::FollowerSpec& f : scenario.followers)
    if (f.start_m.x() != x0)
      throw std::invalid_argument(
          "study: a cost table holds the leader's wake at one x, but the followers fly at x = " +
          std::to_string(x0 / b) + " b and " + std::to_string(f.start_m.x() / b) +
          " b (one would fly in the other's wake): use the wake model");
  // One table per distinct aircraft, spanning the union of its followers' envelope boxes in |y|, z.
  tables_.resize(scenario.followers.size());
  for (std::size_t i = 0; i < scenario.followers.size(); ++i) {
    if (tables_[i]) continue;
    const config::FollowerSpec& f = scenario.followers[i];
    CostTableSpec spec{x0, 0.0, 0.0, 0.0, 0.0, table_step_b * b};
    bool first = true;
    for (const config::FollowerSpec& g : scenario.followers) {
      if (!same_aircraft(g.aircraft, f.aircraft)) continue;
      const auto [y_lo, y_hi] = abs_y_range(g.envelope);
      spec.y_min_m = first ? y_lo : std::min(spec.y_min_m, y_lo);
      spec.y_max_m = first ? y_hi : std::max(spec.y_max_m, y_hi);
      spec.z_min_m = first ? g.envelope.z_min_m : std::min(spec.z_min_m, g.envelope.z_min_m);
      spec.z_max_m = first ? g.envelope.z_max_m : std::max(spec.z_max_m, g.envelope.z_max_m);
      first = false;
    }
    spec.y_min_m = std::max(0.0, spec.y_min_m - kTableMargin_b * b);
    spec.y_max_m += kTableMargin_b * b;
    spec.z_min_m -= kTableMargin_b * b;
    spec.z_max_m += kTableMargin_b * b;
    const auto table = std::make_shared<const CostTable>(*model_, leader, f.aircraft, spec);
    for (std::size_t j = i; j < scenario.followers.size(); ++j)
      if (same_aircraft(scenario.followers[j].aircraft, f.aircraft)) tables_[j] = table;
  }
}

sim::RunOptions StudyContext::run_options() const {
  sim::RunOptions options;
  options.tally.find_optima = false;
  options.tally.known_optima = optima_;
  if (source_ == CostSource::Table) {
    // The lambda holds the tables by value (shared pointers): the options outlive nothing.
    options.cost_model = [tables = tables_](std::size_t follower, const Eigen::Vector3d& relative_m) {
      return tables[follower]->delta_cd(std::abs(relative_m.y()), relative_m.z());
    };
  }
  return options;
}

double StudyContext::delta_cd(std::size_t index, const Eigen::Vector3d& relative_m) const {
  if (source_ == CostSource::Table) return tables_.at(index)->delta_cd(std::abs(relative_m.y()), relative_m.z());
  return model_->follower_coefficients(scenario_.leaders.front().aircraft, scenario_.followers.at(index).aircraft, relative_m)
      .delta_cd;
}

}  // namespace upwash::study
