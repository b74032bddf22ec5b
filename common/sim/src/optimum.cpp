#include "upwash/sim/optimum.hpp"

#include <algorithm>
#include <array>
#include <vector>

namespace upwash::sim {

Optimum find_optimum(const aero::WakeModel& model, const aero::AircraftParams& leader,
                     const aero::AircraftParams& follower, double x_m, int side) {
  const double b = leader.span_m;
  auto cost = [&](double y, double z) {
    return model.follower_coefficients(leader, follower, Eigen::Vector3d(x_m, y, z)).delta_cd;
  };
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
  const aero::InducedCoefficients at =
      model.follower_coefficients(leader, follower, Eigen::Vector3d(x_m, best.y, best.z));
  return {best.y, best.z, at.delta_cd, at.delta_cl, -100.0 * at.delta_cd / follower.own_induced_drag()};
}

}  // namespace upwash::sim
