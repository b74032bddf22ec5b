// The safety envelope, alone and behind every controller fed with garbage.
#include "upwash/esc/safety_envelope.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

namespace upwash::esc {
namespace {

using test::kDt_s;
using test::kSpan_m;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A follower only half a span behind: the separation sphere (1 b) cuts a disc of radius
// sqrt(b^2 - (b/2)^2) = 7.92 m out of the y-z plane.
EnvelopeLimits close_limits() {
  EnvelopeLimits l;
  l.x_m = -0.5 * kSpan_m;
  return l;
}
double keep_out_radius(const EnvelopeLimits& l) {
  return std::sqrt(l.min_separation_m * l.min_separation_m - l.x_m * l.x_m);
}
double separation_3d(const EnvelopeLimits& l, const Vec2& p) { return std::sqrt(l.x_m * l.x_m + p.squaredNorm()); }

TEST(SafetyEnvelope, ClampsToTheBox) {
  const EnvelopeLimits l;
  SafetyEnvelope env(l, kDt_s);
  EXPECT_EQ(env.clamp_static(Vec2(100.0, -50.0)), Vec2(l.y_max_m, l.z_min_m));
  EXPECT_EQ(env.clamp_static(Vec2(-kInf, kInf)), Vec2(l.y_min_m, l.z_max_m));
  EXPECT_EQ(env.clamp_static(Vec2(3.0, 2.0)), Vec2(3.0, 2.0));  // inside: untouched
  const Vec2 out = env.apply(Vec2(100.0, 2.0));                 // no last command: no rate cap
  EXPECT_EQ(out, Vec2(l.y_max_m, 2.0));
  EXPECT_EQ(env.clamped_count(), 1u);
}

TEST(SafetyEnvelope, PushesOutOfTheSeparationSphereRadiallyInTheYZPlane) {
  const EnvelopeLimits l = close_limits();
  const SafetyEnvelope env(l, kDt_s);
  const Vec2 inside(2.0, 1.0);
  ASSERT_LT(separation_3d(l, inside), l.min_separation_m);
  const Vec2 out = env.clamp_static(inside);
  EXPECT_NEAR(separation_3d(l, out), l.min_separation_m, 1e-9);
  EXPECT_NEAR(out.normalized().dot(inside.normalized()), 1.0, 1e-12);  // same direction
  EXPECT_TRUE(env.contains(out));
  EXPECT_FALSE(env.contains(inside));
  // On the axis any direction is as near; the rule picks +y.
  EXPECT_NEAR((env.clamp_static(Vec2::Zero()) - Vec2(keep_out_radius(l), 0.0)).norm(), 0.0, 1e-12);
}

TEST(SafetyEnvelope, FindsTheNearestAllowedPointWhereTheRadialPushLeavesTheBox) {
  EnvelopeLimits l = close_limits();
  l.z_min_m = -2.0;
  l.z_max_m = 1.0;  // a thin slab: pushing (0.5, 0.9) radially would end at z ~ 7
  const SafetyEnvelope env(l, kDt_s);
  for (const Vec2& p : {Vec2(0.5, 0.9), Vec2(-3.0, -1.5), Vec2(6.0, 0.99), Vec2(0.0, 0.0)}) {
    const Vec2 q = env.clamp_static(p);
    EXPECT_TRUE(env.contains(q, 1e-9)) << p.transpose();
    // Brute force over a fine grid of the allowed region: nothing is clearly nearer.
    double best = kInf;
    for (double y = l.y_min_m; y <= l.y_max_m; y += 0.01)
      for (double z = l.z_min_m; z <= l.z_max_m; z += 0.01)
        if (env.contains(Vec2(y, z))) best = std::min(best, (Vec2(y, z) - p).norm());
    EXPECT_LE((q - p).norm(), best + 1e-9) << p.transpose();
    EXPECT_GT((q - p).norm(), best - 0.02) << p.transpose();
  }
}

TEST(SafetyEnvelope, CapsTheCommandRate) {
  const EnvelopeLimits l;
  SafetyEnvelope env(l, kDt_s);
  env.reset(Vec2(5.0, 2.0));
  const Vec2 out = env.apply(Vec2(8.0, 6.0));
  EXPECT_NEAR((out - Vec2(5.0, 2.0)).norm(), l.max_rate_mps * kDt_s, 1e-12);
  EXPECT_NEAR((out - Vec2(5.0, 2.0)).normalized().dot(Vec2(3.0, 4.0).normalized()), 1.0, 1e-12);
  EXPECT_EQ(env.apply(out + Vec2(1e-3, 0.0)), out + Vec2(1e-3, 0.0));  // a small step passes
  EXPECT_EQ(env.clamped_count(), 1u);
}

TEST(SafetyEnvelope, RateCapAndSphereTogetherNeverCutThroughTheSphere) {
  const EnvelopeLimits l = close_limits();
  SafetyEnvelope env(l, kDt_s);
  const double r = keep_out_radius(l);
  Vec2 last(r, 0.0);
  env.reset(last);
  for (int k = 0; k < 20000; ++k) {  // keep asking for the far side: the command slides round
    const Vec2 out = env.apply(Vec2(-r, 0.5));
    ASSERT_TRUE(env.contains(out, 1e-9)) << k;
    ASSERT_LE((out - last).norm(), l.max_rate_mps * kDt_s * (1.0 + 1e-12)) << k;
    last = out;
  }
  EXPECT_LT((last - env.clamp_static(Vec2(-r, 0.5))).norm(), 1e-2);  // and it gets there
}

TEST(SafetyEnvelope, NonFiniteRequestHoldsTheLastCommand) {
  SafetyEnvelope env(EnvelopeLimits{}, kDt_s);
  env.reset(Vec2(5.0, 2.0));
  EXPECT_EQ(env.apply(Vec2(kNan, 1.0)), Vec2(5.0, 2.0));
  EXPECT_EQ(env.apply(Vec2(1.0, kInf)), Vec2(5.0, 2.0));
  EXPECT_EQ(env.rejected_count(), 2u);
  // With no last command it falls back to the middle of the box, made safe.
  SafetyEnvelope fresh(close_limits(), kDt_s);
  const Vec2 held = fresh.apply(Vec2(kNan, kNan));
  EXPECT_TRUE(held.allFinite());
  EXPECT_TRUE(fresh.contains(held));
}

TEST(SafetyEnvelope, ResetSetsOrForgetsTheRateReference) {
  SafetyEnvelope env(EnvelopeLimits{}, kDt_s);
  env.reset(Vec2(5.0, 2.0));
  EXPECT_NEAR((env.apply(Vec2(10.0, 2.0)) - Vec2(5.0, 2.0)).norm(), 5e-3, 1e-12);
  env.reset(Vec2(kNan, kNan));  // forget: only the static clamp applies to the next command
  EXPECT_EQ(env.apply(Vec2(10.0, 2.0)), Vec2(10.0, 2.0));
}

TEST(SafetyEnvelope, RejectsLimitsWithoutAnAllowedPosition) {
  EnvelopeLimits l = close_limits();
  l.y_min_m = -1.0, l.y_max_m = 1.0, l.z_min_m = -1.0, l.z_max_m = 1.0;  // all inside the sphere
  EXPECT_THROW(SafetyEnvelope(l, kDt_s), std::invalid_argument);
  l = EnvelopeLimits{};
  l.y_min_m = l.y_max_m;
  EXPECT_THROW(SafetyEnvelope(l, kDt_s), std::invalid_argument);
  l = EnvelopeLimits{};
  l.max_rate_mps = 0.0;
  EXPECT_THROW(SafetyEnvelope(l, kDt_s), std::invalid_argument);
  EXPECT_THROW(SafetyEnvelope(EnvelopeLimits{}, -1e-3), std::invalid_argument);
  l = EnvelopeLimits{};
  l.z_max_m = kNan;
  EXPECT_THROW(SafetyEnvelope(l, kDt_s), std::invalid_argument);
}

TEST(SafetyEnvelope, RandomRequestsNeverLeaveIt) {
  const EnvelopeLimits l = close_limits();
  SafetyEnvelope env(l, kDt_s);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), mag(0.0, 300.0);
  const auto wild = [&]() {
    switch (rng() % 6) {
      case 0:
        return kNan;
      case 1:
        return u(rng) > 0 ? kInf : -kInf;
      case 2:
        return u(rng) * std::pow(10.0, mag(rng));
      default:
        return 20.0 * u(rng);  // mostly near the sphere
    }
  };
  Vec2 last = env.apply(Vec2(12.0, 3.0));
  for (int k = 0; k < 100000; ++k) {
    const Vec2 out = env.apply(Vec2(wild(), wild()));
    ASSERT_TRUE(out.allFinite()) << k;
    ASSERT_TRUE(env.contains(out, 1e-9)) << k << ": " << out.transpose();
    ASSERT_GE(separation_3d(l, out), l.min_separation_m - 1e-9) << k;
    ASSERT_LE((out - last).norm(), l.max_rate_mps * kDt_s * (1.0 + 1e-12)) << k;
    last = out;
  }
}

// --- every controller, fed garbage, keeps every command inside the envelope ------------------

struct GarbageCase {
  const char* controller;
  bool gate_open;  // also with the sample gate disabled, so the envelope alone must hold
};
void PrintTo(const GarbageCase& c, std::ostream* os) { *os << c.controller << (c.gate_open ? "/gate-open" : "/gate"); }

std::unique_ptr<ExtremumSeeker> make_seeker(const GarbageCase& c, const EnvelopeLimits& env) {
  SampleGate gate;
  if (c.gate_open) gate.max_abs_cost = gate.position_margin_m = kInf;
  const std::string name = c.controller;
  if (name == "nr") {
    NewtonRaphsonParams p;
    p.gate = gate;
    return make_newton_raphson(p, env, kDt_s);
  }
  if (name == "classic") {
    ClassicEkfParams p;
    p.gate = gate;
    return make_classic_ekf(p, env, kDt_s);
  }
  PerturbationParams p;
  p.gate = gate;
  return make_perturbation(p, env, kDt_s);
}

class GarbageIn : public testing::TestWithParam<GarbageCase> {};

TEST_P(GarbageIn, EveryCommandIsFiniteInTheBoxOutsideTheSphereAndWithinTheRateCap) {
  const EnvelopeLimits l = close_limits();
  const SafetyEnvelope checker(l, kDt_s);
  auto seeker = make_seeker(GetParam(), l);
  // The bowl's optimum lies inside the keep-out disc: the controllers push against the sphere.
  test::QuadraticBowl bowl;
  bowl.optimum_m = Vec2(2.0, 1.0);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0), mag(0.0, 300.0);
  const auto huge = [&]() { return u(rng) * std::pow(10.0, mag(rng)); };
  const auto garbage = [&]() {
    switch (rng() % 8) {
      case 0:
        return kNan;
      case 1:
        return kInf;
      case 2:
        return -kInf;
      case 3:
        return 1e300;
      case 4:
        return -1e300;
      case 5:
        return std::numeric_limits<double>::max();
      default:
        return huge();
    }
  };
  const Vec2 start(12.0, 3.0);
  seeker->reset(start);
  Vec2 position = start, last = start;
  std::uint64_t garbage_samples = 0;
  for (int k = 0; k < 20000; ++k) {
    Sample s{k * kDt_s, position, bowl.cost(position)};
    const bool bad_phase = (k / 2000) % 2 == 1;  // bursts of garbage between clean stretches
    if (bad_phase && rng() % 3 != 0) {
      ++garbage_samples;
      switch (rng() % 4) {
        case 0:
          s.cost = garbage();
          break;
        case 1:
          s.position_m = Vec2(garbage(), garbage());
          break;
        case 2:
          s.position_m.y() = garbage(), s.cost = huge();
          break;
        default:
          s.cost = huge();
          break;  // random huge cost (finite)
      }
    }
    const Vec2 command = seeker->step(s);
    ASSERT_TRUE(command.allFinite()) << "tick " << k;
    ASSERT_TRUE(checker.contains(command, 1e-9)) << "tick " << k << ": " << command.transpose();
    ASSERT_GE(separation_3d(l, command), l.min_separation_m - 1e-9) << "tick " << k;
    ASSERT_LE((command - last).norm(), l.max_rate_mps * kDt_s * (1.0 + 1e-12)) << "tick " << k;
    ASSERT_TRUE(seeker->estimate().centre_m.allFinite()) << "tick " << k;
    ASSERT_TRUE(seeker->estimate().state.allFinite()) << "tick " << k;
    last = position = command;
  }
  ASSERT_GT(garbage_samples, 5000u);
  const SeekerCounters c = seeker->counters();
  if (!GetParam().gate_open) {
    EXPECT_GT(c.skipped_samples, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Controllers, GarbageIn,
                         testing::Values(GarbageCase{"nr", false}, GarbageCase{"nr", true},
                                         GarbageCase{"classic", false}, GarbageCase{"classic", true},
                                         GarbageCase{"perturbation", false}, GarbageCase{"perturbation", true}),
                         [](const testing::TestParamInfo<GarbageCase>& i) {
                           return std::string(i.param.controller) + (i.param.gate_open ? "_gate_open" : "_gated");
                         });

}  // namespace
}  // namespace upwash::esc
