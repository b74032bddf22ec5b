#include "upwash/sim/optimum.hpp"

#include <algorithm>
#include <array>
#include <vector>

namespace upwash::sim {

Optimum find_optimum(const std::function<aero::InducedCoefficients(double y_m, double z_m)>& coefficients,
                     double span_m, double own_induced_drag, int side) {
  const double b = span_m;
  auto cost = [&](double y, double z) { return coefficients(y, z).delta_cd; };
  // Grid: 0.025 b cells, fine enough that the basin of the optimum (about 0.5 b wide) holds many.
  constexpr int kNy = 121, kNz = 81;
  struct Cell {
    double f, y, z;
  };
  std::vector<Cell> cells;
  cells.reserve(kNy * kNz);
  for (int i = 0; i < kNy; ++i)
    for (int j = 0; j < kNz; ++j) {
      const double y = side * 3.0 * b * i / (kNy - 1);
      const double z = -b + 2.0 * b * j / (kNz - 1);
      cells.push_back({cost(y, z), y, z});
    }
  std::partial_sort(cells.begin(), cells.begin() + 4, cells.end(),
                    [](const Cell& a, const Cell& c) { return a.f < c.f; });

  Cell best = cells.front();
  for (int c = 0; c < 4; ++c) {  // refine the best few cells; keep the lowest
    Cell cur = cells[c];
    double step = 0.025 * b;
    while (step > 1e-6 * b) {
      bool moved = false;
      for (const auto& [dy, dz] : std::array<std::pair<double, double>, 4>{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}}) {
        const double y = cur.y + dy * step, z = cur.z + dz * step;
        if (side * y < 0.0) continue;
        const double f = cost(y, z);
        if (f < cur.f) {
          cur = {f, y, z};
          moved = true;
        }
      }
      if (!moved) step *= 0.5;
    }
    if (cur.f < best.f) best = cur;
  }
  const aero::InducedCoefficients at = coefficients(best.y, best.z);
  return {best.y, best.z, at.delta_cd, at.delta_cl, -100.0 * at.delta_cd / own_induced_drag};
}

Optimum find_optimum(const aero::WakeModel& model, const aero::AircraftParams& leader,
                     const aero::AircraftParams& follower, double x_m, int side) {
  return find_optimum(
      [&](double y, double z) { return model.follower_coefficients(leader, follower, Eigen::Vector3d(x_m, y, z)); },
      leader.span_m, follower.own_induced_drag(), side);
}

Optimum find_formation_optimum(const aero::WakeModel& model, const config::Scenario& sc, std::size_t follower,
                               const std::vector<aero::AircraftPose>& poses) {
  const config::FollowerSpec& f = sc.followers.at(follower);
  const std::size_t me = sc.follower_member(follower), ahead = sc.followed_member(follower);
  std::vector<aero::FormationMember> members;
  for (std::size_t m = 0; m < sc.members(); ++m) members.push_back({sc.member_aircraft(m), poses.at(m)});
  const double alpha = sc.member_aircraft(ahead).alpha_rad;
  auto at = [&](double y, double z) {
    aero::FormationMember self{f.aircraft, {aero::body_to_world(poses[ahead], alpha, Eigen::Vector3d(f.start_m.x(), y, z)),
                                            poses[ahead].yaw_rad}};
    members[me] = self;  // formation_coefficients skips the follower itself by its position
    return aero::formation_coefficients(model, members, self);
  };
  return find_optimum(at, sc.span_m(), f.aircraft.own_induced_drag(), f.start_m.y() >= 0 ? 1 : -1);
}

}  // namespace upwash::sim
