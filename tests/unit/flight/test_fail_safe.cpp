// The follower's fail-safe: normal -> hold -> stand-off -> rejoin -> normal, with its bounds.
#include <gtest/gtest.h>

#include <cmath>

#include "upwash/flight/fail_safe.hpp"

namespace upwash::flight {
namespace {

constexpr double kDt = 1e-3;
constexpr double kSpan = 9.144;

FailSafeParams params() {
  FailSafeParams p;
  p.outboard_m = kSpan;
  p.y_min_m = 0.5 * kSpan;
  p.y_max_m = 4.0 * kSpan;
  return p;
}

TEST(FailSafe, HoldsThenStandsOffOutboardThenRejoins) {
  FailSafe fs(params(), kDt);
  const Eigen::Vector2d esc(0.85 * kSpan, 0.1 * kSpan), at = esc;
  double t = 0.0;
  auto tick = [&](double inputs_at, double followed_at, const Eigen::Vector2d& command) {
    t += kDt;
    return fs.update(t, inputs_at, followed_at, command, at);
  };
  // Fresh inputs: the ESC's command flies.
  for (int k = 0; k < 100; ++k) EXPECT_EQ(tick(t, t, esc), esc);
  EXPECT_EQ(fs.mode(), FollowerMode::normal);
  // Inputs stop at t0: normal until hold_after_s, then hold (the last command), until stand_off_after_s.
  const double t0 = t;
  double hold_at = -1.0, stand_off_at = -1.0;
  double last_y = esc.x();
  while (t < t0 + 7.0) {
    const Eigen::Vector2d c = tick(t0, t, esc);  // the newest command it holds, from before t0
    if (fs.mode() == FollowerMode::hold && hold_at < 0) hold_at = t - t0;
    if (fs.mode() == FollowerMode::stand_off && stand_off_at < 0) stand_off_at = t - t0;
    if (fs.mode() == FollowerMode::hold) {
      EXPECT_EQ(c, esc);
    }
    if (fs.mode() == FollowerMode::stand_off) {
      EXPECT_GE(c.x(), last_y - 1e-12) << "the path to the station never turns inboard";
      EXPECT_LE(std::abs(c.x() - last_y), params().rate_mps * kDt + 1e-12) << "rate-limited";
      EXPECT_NEAR(c.y(), at.y(), 1e-12) << "at the height it was at";
      last_y = c.x();
    }
  }
  EXPECT_NEAR(hold_at, 0.2, 2 * kDt);
  EXPECT_NEAR(stand_off_at, 2.0, 2 * kDt);
  EXPECT_NEAR(fs.command_m().x(), esc.x() + kSpan, 1e-9) << "1 b outboard, reached 4.6 s into the stand-off at 2 m/s";
  // Inputs back: rejoin, rate-limited, then normal.
  int rejoin_ticks = 0;
  while (true) {
    tick(t, t, esc);
    if (fs.mode() != FollowerMode::rejoin) break;
    ++rejoin_ticks;
    ASSERT_LT(rejoin_ticks, 10000);
  }
  EXPECT_EQ(fs.mode(), FollowerMode::normal);
  EXPECT_NEAR(rejoin_ticks * kDt, kSpan / params().rate_mps, 2 * kDt);
  EXPECT_EQ(fs.command_m(), esc);
}

TEST(FailSafe, TheStationStaysInTheEnvelopeAndALostLeaderIsEnough) {
  FailSafeParams p = params();
  p.y_max_m = 1.2 * kSpan;  // less than 1 b outboard of where it is
  FailSafe fs(p, kDt);
  const Eigen::Vector2d at(0.85 * kSpan, 0.0);
  double t = 0.0;
  for (int k = 0; k < 3000; ++k) {
    t += kDt;
    fs.update(t, t, 0.0, at, at);  // commands and replies come, the followed aircraft's Pose does not
  }
  EXPECT_EQ(fs.mode(), FollowerMode::stand_off);
  for (int k = 0; k < 10000; ++k) {
    t += kDt;
    fs.update(t, t, 0.0, at, at);
  }
  EXPECT_NEAR(fs.command_m().x(), p.y_max_m, 1e-12);
}

TEST(FailSafe, ARightSideFollowerGoesRight) {
  FailSafeParams p = params();
  p.y_min_m = -4.0 * kSpan;
  p.y_max_m = -0.5 * kSpan;
  FailSafe fs(p, kDt);
  const Eigen::Vector2d at(-0.85 * kSpan, 0.0);
  double t = 0.0;
  for (int k = 0; k < 8000; ++k) {
    t += kDt;
    fs.update(t, 0.0, 0.0, at, at);
  }
  EXPECT_NEAR(fs.command_m().x(), at.x() - kSpan, 1e-9);
}

}  // namespace
}  // namespace upwash::flight
