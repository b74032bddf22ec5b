// Shared by the esc unit tests: quadratic bowls with realistic scales and a closed loop with an
// ideal autopilot (the aircraft is where it was told to be one tick ago).
#pragma once

#include "upwash/esc/extremum_seeker.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <ostream>
#include <vector>

namespace upwash::esc::test {

constexpr double kSpan_m = 9.144;                // b
constexpr double kTolerance_m = 0.02 * kSpan_m;  // 0.02 b = 0.18 m: "converged"
constexpr double kDt_s = 1e-3;

/// f = f_min + 1/2 (x - x*)^T diag(curvature) (x - x*): Delta C_D-like values around -2e-3.
struct QuadraticBowl {
  Vec2 optimum_m{8.5, 2.2};
  Vec2 curvature_per_m2{5e-5, 2e-4};
  double f_min = -2e-3;
  double cost(const Vec2& x) const {
    const Vec2 d = x - optimum_m;
    return f_min + 0.5 * (curvature_per_m2.array() * d.array() * d.array()).sum();
  }
  Vec2 gradient(const Vec2& x) const { return (curvature_per_m2.array() * (x - optimum_m).array()).matrix(); }
};

/// One closed-loop case: a bowl and a start.
struct BowlCase {
  Vec2 curvature_per_m2;
  Vec2 start_m;
};
inline std::ostream& operator<<(std::ostream& os, const BowlCase& c) {
  return os << "H=(" << c.curvature_per_m2.x() << "," << c.curvature_per_m2.y() << ")/m^2 start=(" << c.start_m.x()
            << "," << c.start_m.y() << ")m";
}

/// The bowls every controller must converge on: the brief's diag(5e-5, 2e-4) and others, from
/// starts 10-14 m away on all sides of x* = (8.5, 2.2).
inline std::vector<BowlCase> standard_bowl_cases() {
  const std::vector<Vec2> curvatures{{5e-5, 2e-4}, {2e-4, 5e-5}, {1e-4, 1e-4}, {2e-5, 5e-4}, {5e-4, 2e-5}};
  const std::vector<Vec2> starts{{2.4 * kSpan_m, 0.6 * kSpan_m}, {-4.0, 2.0}, {8.5, 13.0}, {0.0, -6.0}};
  std::vector<BowlCase> cases;
  for (const auto& h : curvatures)
    for (const auto& s : starts) cases.push_back({h, s});
  return cases;
}

struct ClosedLoopResult {
  double settle_s = 0.0;              // last time the centre was farther than kTolerance_m from x*
  double final_error_m = 0.0;         // |centre - x*| at the end
  double max_error_last_10s_m = 0.0;  // worst |centre - x*| over the last 10 s
  double max_command_step_m = 0.0;    // largest |command_k - command_{k-1}|
  std::vector<Vec2> centres_m;        // one per tick
  std::vector<Vec2> commands_m;       // one per tick
};

/// Runs `seeker` from `start` for `duration_s` with an ideal autopilot.
inline ClosedLoopResult run_closed_loop(ExtremumSeeker& seeker, const std::function<double(const Vec2&)>& cost,
                                        const Vec2& optimum_m, const Vec2& start_m, double duration_s = 60.0) {
  ClosedLoopResult r;
  seeker.reset(start_m);
  Vec2 position = start_m;
  const int ticks = static_cast<int>(std::lround(duration_s / kDt_s));
  r.centres_m.reserve(static_cast<std::size_t>(ticks));
  r.commands_m.reserve(static_cast<std::size_t>(ticks));
  for (int k = 0; k < ticks; ++k) {
    const double t = k * kDt_s;
    const Vec2 command = seeker.step({t, position, cost(position)});
    r.max_command_step_m = std::max(r.max_command_step_m, (command - position).norm());
    position = command;
    const Vec2 centre = seeker.estimate().centre_m;
    const double err = (centre - optimum_m).norm();
    if (err > kTolerance_m) r.settle_s = t;
    if (t >= duration_s - 10.0) r.max_error_last_10s_m = std::max(r.max_error_last_10s_m, err);
    r.centres_m.push_back(centre);
    r.commands_m.push_back(command);
  }
  r.final_error_m = (seeker.estimate().centre_m - optimum_m).norm();
  return r;
}

}  // namespace upwash::esc::test
