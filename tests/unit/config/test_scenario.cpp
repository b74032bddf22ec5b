#include "upwash/config/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using upwash::config::parse_scenario;
using upwash::config::Scenario;
using upwash::config::ScenarioError;

namespace {

const std::string kMinimal = R"(
name: t
followers:
  - id: f1
    start: [-3b, 2.4b, 0.6b]
)";

/// The one-line error a scenario text is refused with ("" if accepted).
std::string refusal(const std::string& text) {
  try {
    parse_scenario(text, "test.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Scenario, MinimalUsesPaperDefaults) {
  const Scenario sc = parse_scenario(kMinimal, "test.yaml");
  ASSERT_EQ(sc.followers.size(), 1u);
  const double b = 9.144;
  EXPECT_DOUBLE_EQ(sc.followers[0].start_m.x(), -3 * b);
  EXPECT_DOUBLE_EQ(sc.followers[0].start_m.y(), 2.4 * b);
  EXPECT_DOUBLE_EQ(sc.dt_s, 1e-3);
  EXPECT_EQ(sc.ticks(), 20000u);
  EXPECT_DOUBLE_EQ(sc.leaders.front().aircraft.speed_mps, 152.0);
  EXPECT_GT(sc.followers[0].envelope.y_min_m, 0.0) << "a left follower's box stays on the left";
}

TEST(Scenario, RefusesUnknownKeyNamingFileAndKey) {
  const std::string e = refusal(kMinimal + "bogus: 1\n");
  EXPECT_EQ(e, "test.yaml: bogus: unknown key");
  const std::string nested = refusal(R"(
followers:
  - id: f1
    start: [-3b, 2.4b, 0.6b]
    nr: {gama: 1}
)");
  EXPECT_EQ(nested, "test.yaml: followers[0].nr.gama: unknown key");
}

TEST(Scenario, RefusesWrongType) {
  EXPECT_NE(refusal("dt_s: fast\n" + kMinimal).find("test.yaml: dt_s: expected a number"), std::string::npos);
  EXPECT_NE(refusal(R"(
followers:
  - start: [-3b, 2.4b]
)")
                .find("followers[0].start: expected a list of 3 numbers"),
            std::string::npos);
  EXPECT_NE(refusal("followers: 3\n").find("followers: required"), std::string::npos);
}

TEST(Scenario, RefusesNonFiniteNumbers) {
  EXPECT_NE(refusal("duration_s: .inf\n" + kMinimal).find("test.yaml: duration_s: must be finite"), std::string::npos);
  EXPECT_NE(refusal("duration_s: nan\n" + kMinimal).find("duration_s: must be finite"), std::string::npos);
}

TEST(Scenario, RefusesFollowerInsideMinimumSeparation) {
  const std::string e = refusal(R"(
followers:
  - start: [-0.5b, 0.3b, 0.1b]
)");
  EXPECT_NE(e.find("test.yaml: followers[0].start: inside the minimum separation"), std::string::npos) << e;
}

TEST(Scenario, RefusesUnknownChoiceListingValidOnes) {
  const std::string e = refusal(R"(
followers:
  - start: [-3b, 2.4b, 0.6b]
    controller: pid
)");
  EXPECT_EQ(e, "test.yaml: followers[0].controller: unknown value 'pid' (valid: nr, classic, perturbation, qls)");
}

TEST(Scenario, RefusesBadWakeOptionNamingIt) {
  const std::string e = refusal("wake: {core_radius_b: -1}\n" + kMinimal);
  EXPECT_EQ(e.rfind("test.yaml: wake.core_radius_b: ", 0), 0u) << e;
}

TEST(Scenario, ErrorIsOneLine) {
  for (const std::string& bad : {std::string("bogus: 1\n") + kMinimal, std::string("dt_s: [1\n")}) {
    const std::string e = refusal(bad);
    ASSERT_FALSE(e.empty());
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(Scenario, LengthsInSpansOrMetres) {
  EXPECT_DOUBLE_EQ(upwash::config::parse_length("2.4b", 10.0), 24.0);
  EXPECT_DOUBLE_EQ(upwash::config::parse_length("-3", 10.0), -3.0);
  EXPECT_THROW(upwash::config::parse_length("3 m", 10.0), std::invalid_argument);
  EXPECT_THROW(upwash::config::parse_length("b", 10.0), std::invalid_argument);
}

TEST(Scenario, ResolvedYamlParsesBackToTheSameScenario) {
  const Scenario sc = parse_scenario(kMinimal + "wake: {core_radius_b: 0.07, stations: 15}\n", "test.yaml");
  const Scenario back = parse_scenario(upwash::config::to_yaml(sc), "resolved.yaml");
  EXPECT_EQ(upwash::config::to_yaml(back), upwash::config::to_yaml(sc));
  EXPECT_DOUBLE_EQ(back.wake.core_radius_b, 0.07);
  EXPECT_EQ(back.wake.stations, 15);
  using upwash::esc::NewtonRaphsonParams;
  EXPECT_EQ(back.followers[0].controller.params<NewtonRaphsonParams>().filter.q_diag,
            sc.followers[0].controller.params<NewtonRaphsonParams>().filter.q_diag);
}

TEST(Scenario, ShippedScenariosLoadAndPaperSingleMatchesBuiltIn) {
  for (const auto& entry : std::filesystem::directory_iterator(UPWASH_SCENARIO_DIR))
    EXPECT_NO_THROW(upwash::config::load_scenario(entry.path().string())) << entry.path();
  const Scenario file = upwash::config::load_scenario(std::string(UPWASH_SCENARIO_DIR) + "/paper-single.yaml");
  Scenario builtin = upwash::config::paper_single_scenario();
  EXPECT_EQ(upwash::config::to_yaml(file), upwash::config::to_yaml(builtin));
}

TEST(Scenario, RefusesNumbersWithTrailingCharacters) {
  EXPECT_EQ(refusal("dt_s: 1.5abc\n" + kMinimal), "test.yaml: dt_s: expected a number, got '1.5abc'");
  EXPECT_EQ(refusal(kMinimal + "    nr: {gamma: 4e-4x}\n"),
            "test.yaml: followers[0].nr.gamma: expected a number, got '4e-4x'");
  EXPECT_EQ(refusal(kMinimal + "    nr: {differences: 2.5}\n"),
            "test.yaml: followers[0].nr.differences: expected an integer, got '2.5'");
}

TEST(Scenario, RangesAndListsKeepTheirReasons) {
  EXPECT_EQ(refusal("dt_s: -1\n" + kMinimal), "test.yaml: dt_s: must be > 0, got -1");
  EXPECT_EQ(refusal(kMinimal + "    noise_std: -1\n"), "test.yaml: followers[0].noise_std: must be >= 0, got -1");
  EXPECT_EQ(refusal(kMinimal + "    reference_tau_s: -0.2\n"),
            "test.yaml: followers[0].reference_tau_s: must be >= 0, got -0.2");
  EXPECT_EQ(refusal(kMinimal + "    nr: {differences: 0}\n"),
            "test.yaml: followers[0].nr.differences: must be >= 1, got 0");
  EXPECT_EQ(refusal(kMinimal + "    nr: {q_diag: [1, 1, 0, 1]}\n"),
            "test.yaml: followers[0].nr.q_diag: entries must be > 0");
  EXPECT_EQ(refusal(kMinimal + "    nr: {s0: [1, 2]}\n"),
            "test.yaml: followers[0].nr.s0: expected a list of 4 numbers");
  EXPECT_EQ(refusal(kMinimal + "    classic: {r_diag: [1, 2, 3]}\n"),
            "test.yaml: followers[0].classic.r_diag: expected 1 or 10 entries (one per difference)");
  EXPECT_EQ(refusal(kMinimal + "    nr: {r_diag: [1, x]}\n"),
            "test.yaml: followers[0].nr.r_diag[1]: expected a number, got 'x'");
  EXPECT_EQ(refusal(kMinimal + "    perturbation: {dither: {amplitude: 3 m}}\n"),
            "test.yaml: followers[0].perturbation.dither.amplitude: expected a length (metres, or spans as '2.4b'), "
            "got '3 m'");
  EXPECT_EQ(refusal(kMinimal + "    envelope: {y_min: 3b, y_max: 2b}\n"),
            "test.yaml: followers[0].envelope.y_min: must be below y_max");
  EXPECT_EQ(refusal(kMinimal + "    nr: {guard: wild}\n"),
            "test.yaml: followers[0].nr.guard: unknown value 'wild' (valid: saddle-free, raw)");
  EXPECT_EQ(refusal("wake: {stations: 0}\n" + kMinimal), "test.yaml: wake.stations: must be >= 1, got 0");
  EXPECT_EQ(refusal("wake: {colour: red}\n" + kMinimal), "test.yaml: wake.colour: unknown key");
  EXPECT_EQ(refusal("leader: {id: ''}\n" + kMinimal), "test.yaml: leader.id: must be 1 to 31 characters");
  EXPECT_EQ(refusal("leaders: [{id: ''}]\n" + kMinimal), "test.yaml: leaders[0].id: must be 1 to 31 characters");
  EXPECT_EQ(
      refusal(R"(
followers:
  - start: [-3b, 2.4b, 0.6b]
    follows: someone
)"),
      "test.yaml: followers[0].follows: unknown aircraft 'someone'");
  EXPECT_EQ(refusal("followers:\n  - id: f1\n"),
            "test.yaml: followers[0].start: required: [x, y, z] in the followed aircraft's body frame, e.g. [-3b, "
            "2.4b, 0.6b]");
}

TEST(Scenario, FormationsAreRefusedWithTheirReason) {
  EXPECT_EQ(refusal(R"(
followers:
  - {id: a, follows: b, start: [-3b, 2b, 0]}
  - {id: b, follows: a, start: [-3b, 2b, 0]}
)"),
            "test.yaml: followers[0].follows: a cycle: a follows b follows a (every chain must end at a leader)");
  EXPECT_EQ(refusal("followers:\n  - {id: a, follows: a, start: [-3b, 2b, 0]}\n"),
            "test.yaml: followers[0].follows: a follower cannot follow itself");
  EXPECT_EQ(refusal("leader: {id: x}\nleaders: [{id: y}]\n" + kMinimal),
            "test.yaml: leader: give either `leader:` (one) or `leaders:` (a list)");
  EXPECT_EQ(refusal("leaders: [{id: x}, {id: x}]\n" + kMinimal), "test.yaml: leaders[1].id: duplicate id 'x'");
  // Two leaders 0.5 b apart.
  EXPECT_EQ(refusal("leaders: [{id: x}, {id: y, lateral: 0.5b}]\nfollowers:\n  - {follows: x, start: [-3b, 2b, 0]}\n"),
            "test.yaml: leaders[1].lateral: starts 4.572 m from 'x', inside the minimum separation of 9.144 m");
  // Two followers behind two leaders 1.5 b apart: their starts are 0.6 b apart.
  EXPECT_EQ(refusal(R"(
leaders: [{id: x}, {id: y, lateral: 1.5b}]
followers:
  - {id: a, follows: x, start: [-3b, 0.6b, 0], envelope: {y_min: 0.5b, y_max: 0.7b}}
  - {id: c, follows: y, start: [-3b, -0.3b, 0], envelope: {y_min: -0.4b, y_max: -0.2b}}
)"),
            "test.yaml: followers[1].start: starts 5.486 m from 'a', inside the minimum separation of 9.144 m");
  // Mirrored followers whose boxes reach to 0.2 b of the centre line can come 0.4 b apart.
  EXPECT_EQ(refusal(R"(
followers:
  - {id: a, start: [-3b, 2b, 0], envelope: {y_min: 0.2b}}
  - {id: c, start: [-3b, -2b, 0]}
)"),
            "test.yaml: followers[1].envelope: its envelope lets it come within 6.401 m of 'a' (minimum separation "
            "9.144 m): narrow the envelopes so they keep apart");
  EXPECT_EQ(refusal(R"(
followers:
  - {id: a, start: [-3b, 2b, 0]}
  - {id: c, follows: a, start: [-3b, 2b, 0]}
)"),
            "test.yaml: followers[1].nr.dither: the same dither frequency as 'a', which it follows: give it its own "
            "(omega_y_rps, omega_z_rps; the shipped chains alternate 30 and 44)");
}

TEST(Scenario, SeveralLeadersAndChainsAreMembersInFileOrder) {
  const Scenario sc = parse_scenario(R"(
leaders:
  - {id: east}
  - {id: west, lateral: -12b, along: 3b}
followers:
  - {id: e2, follows: e1, start: [-3b, 1.4b, 0.3b], nr: {dither: {omega_y_rps: 37, omega_z_rps: 37}}}
  - {id: e1, start: [-3b, 1.4b, 0.3b]}
  - {id: w1, follows: west, start: [-3b, -1.4b, 0.3b]}
)",
                                     "test.yaml");
  ASSERT_EQ(sc.members(), 5u);
  EXPECT_EQ(sc.member_id(1), "west");
  EXPECT_EQ(sc.member_id(2), "e2");
  EXPECT_EQ(sc.followers[1].follows, "east") << "the default is the first leader";
  EXPECT_EQ(sc.followed_member(0), 3u);
  EXPECT_EQ(sc.find_member("w1"), 4);
  EXPECT_EQ(sc.find_member("nobody"), -1);
  EXPECT_DOUBLE_EQ(sc.leaders[1].lateral_m, -12 * 9.144);
  const std::vector<upwash::config::ReachBox> boxes = upwash::config::reach_boxes(sc);
  EXPECT_DOUBLE_EQ(boxes[2].lo_m.x(), -6 * 9.144) << "a chain adds up";
  EXPECT_DOUBLE_EQ(boxes[2].lo_m.y(), 1.0 * 9.144);
  EXPECT_DOUBLE_EQ(boxes[4].hi_m.y(), -12.5 * 9.144);
  const Scenario again = parse_scenario(upwash::config::to_yaml(sc), "resolved.yaml");
  EXPECT_EQ(upwash::config::to_yaml(again), upwash::config::to_yaml(sc));
}

TEST(Scenario, SpansAndDegreesAreConverted) {
  const Scenario sc = parse_scenario(R"(
leader:
  aircraft: {span_m: 10, alpha_deg: 90}
  meander_amplitude: 0.5b
followers:
  - start: [-3b, 2.4b, 0.6b]
    nr: {dither: {amplitude: 0.01b}}
)",
                                     "test.yaml");
  EXPECT_DOUBLE_EQ(sc.leaders.front().meander_amplitude_m, 5.0);
  EXPECT_DOUBLE_EQ(sc.leaders.front().aircraft.alpha_rad, 3.14159265358979323846 / 2);
  EXPECT_DOUBLE_EQ(sc.followers[0].start_m.y(), 24.0) << "followers count spans of the leader";
  EXPECT_DOUBLE_EQ(sc.followers[0].controller.params<upwash::esc::NewtonRaphsonParams>().dither.amplitude_m, 0.1);
}

TEST(Scenario, ControllerChoiceGoesThroughTheRegistry) {
  const Scenario sc = parse_scenario(kMinimal + "    controller: classic\n    classic: {gain: 7}\n", "test.yaml");
  EXPECT_EQ(sc.followers[0].controller.chosen(), "classic");
  EXPECT_TRUE(sc.followers[0].controller.chosen_is<upwash::esc::ClassicEkfParams>());
  EXPECT_EQ(sc.followers[0].controller.params<upwash::esc::ClassicEkfParams>().gain, 7.0);
  EXPECT_EQ(sc.followers[0].controller.make(sc.followers[0].envelope, sc.dt_s)->name(), "classic");
  const std::string yaml = upwash::config::to_yaml(sc);
  EXPECT_NE(yaml.find("    controller: classic\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("    classic: {gain: 7, differences: 10, "), std::string::npos) << yaml;
}

TEST(Scenario, MissingFileIsRefused) {
  EXPECT_THROW(upwash::config::load_scenario("/nonexistent/x.yaml"), ScenarioError);
}

TEST(Scenario, RobustnessConditionsAreScenarioOptions) {
  const Scenario sc = parse_scenario(
      "leader: {path: turn, turn_rate_dps: 3, turn_start_s: 30, turn_duration_s: 30}\n" + kMinimal +
          "    noise_fraction: 0.01\n    bias_drift_per_s: 1e-4\n    autopilot: second-order\n"
          "    second_order: {natural_freq_rps: 1}\n",
      "test.yaml");
  EXPECT_EQ(sc.leaders[0].path, upwash::config::PathKind::Turn);
  const auto& f = sc.followers[0];
  EXPECT_DOUBLE_EQ(f.effective_noise_std(), 0.01 * f.aircraft.own_induced_drag());
  EXPECT_NEAR(f.effective_noise_std(), 5.1e-5, 0.1e-5) << "1 % of C_L^2 / (pi e0 AR)";
  EXPECT_DOUBLE_EQ(f.bias_drift_per_s, 1e-4);
  EXPECT_DOUBLE_EQ(f.second_order.natural_freq_rps, 1.0);
  EXPECT_EQ(refusal(kMinimal + "    noise_fraction: 0.01\n    noise_std: 1e-8\n"),
            "test.yaml: followers[0].noise_fraction: give either noise_std (absolute) or noise_fraction (of the own "
            "induced drag)");
  EXPECT_EQ(refusal("leaders: [{id: a, path: turn}, {id: b, lateral: 10b}]\n" + kMinimal),
            "test.yaml: leaders[0].path: a turn is allowed with one leader only");
  const Scenario back = parse_scenario(upwash::config::to_yaml(sc), "again.yaml");
  EXPECT_EQ(back.followers[0].noise_fraction, 0.01) << "to_yaml keeps the new keys";
  EXPECT_EQ(back.leaders[0].turn_rate_dps, 3.0);
}
