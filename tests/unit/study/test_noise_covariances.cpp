#include "upwash/study/noise_covariances.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace upwash;

namespace {

study::NoiseCovariances awkward_values() {
  // Values that a short decimal would not reproduce: the file must round-trip them exactly.
  study::NoiseCovariances c;
  c.q_diag = Eigen::Vector4d(1.0 / 3.0 * 1e-9, 2.718281828459045e-11, 1e-13 * std::sqrt(2.0), 7.77e-14);
  for (int n = 1; n <= 10; ++n) c.r_diag.push_back(1e-17 * (1.0 + n / 7.0));
  return c;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("upwash_" + std::to_string(::getpid()) + "_" + name)).string();
}

std::string error_of(const std::string& text) {
  try {
    (void)study::parse_tuned_yaml(text, "t.yaml");
  } catch (const study::TunedFileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(TunedFile, RoundTripsExactlyThroughAFile) {
  const study::NoiseCovariances c = awkward_values();
  const std::string path = temp_path("tuned.yaml");
  study::save_tuned_file(path, c, "line one\nline two");
  EXPECT_EQ(study::load_tuned_file(path), c);
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "# line one");
  std::filesystem::remove(path);
}

TEST(TunedFile, PastesUnderAFollowersNrKey) {
  // The file's text, indented under `nr:`, is a valid scenario that carries the same Q and R.
  const study::NoiseCovariances c = awkward_values();
  std::istringstream lines(study::to_tuned_yaml(c, "provenance"));
  std::string yaml = "name: pasted\nfollowers:\n  - start: [-3b, 2.4b, 0.6b]\n    nr:\n";
  for (std::string line; std::getline(lines, line);) yaml += "      " + line + "\n";
  const config::Scenario sc = config::parse_scenario(yaml, "pasted.yaml");
  ASSERT_EQ(sc.followers.size(), 1u);
  EXPECT_EQ(sc.followers[0].controller.params<esc::NewtonRaphsonParams>().filter.q_diag, c.q_diag);
  EXPECT_EQ(sc.followers[0].controller.params<esc::NewtonRaphsonParams>().filter.r_diag, c.r_diag);
}

TEST(TunedFile, AppliedToAScenarioSurvivesItsResolvedYaml) {
  // `sim --tuned` writes the resolved scenario (to_yaml) into the run folder: the tuned values
  // must come back from it.
  config::Scenario sc = config::paper_single_scenario();
  config::FollowerSpec classic = sc.followers[0];
  classic.id = "classic1";
  classic.controller.choose<esc::ClassicEkfParams>();
  classic.start_m.y() = -classic.start_m.y();
  classic.envelope = config::default_envelope(classic.start_m, sc.span_m());
  sc.followers.push_back(classic);
  const study::NoiseCovariances c = awkward_values();
  EXPECT_EQ(study::apply_to_newton_raphson_followers(sc, c), 1);
  const config::Scenario back = config::parse_scenario(config::to_yaml(sc), "resolved.yaml");
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(back.followers[0].controller.params<esc::NewtonRaphsonParams>().filter.q_diag[i] / c.q_diag[i], 1.0,
                1e-9);
  ASSERT_EQ(back.followers[0].controller.params<esc::NewtonRaphsonParams>().filter.r_diag.size(), 10u);
  for (std::size_t n = 0; n < 10; ++n)
    EXPECT_NEAR(back.followers[0].controller.params<esc::NewtonRaphsonParams>().filter.r_diag[n] / c.r_diag[n], 1.0,
                1e-9);
  EXPECT_EQ(back.followers[1].controller.params<esc::NewtonRaphsonParams>().filter.q_diag,
            esc::NewtonRaphsonParams{}.filter.q_diag)
      << "the classic follower is left alone";
}

TEST(TunedFile, RSizeMustFitTheDifferences) {
  config::Scenario sc = config::paper_single_scenario();
  study::NoiseCovariances c = awkward_values();
  c.r_diag.resize(3);
  EXPECT_THROW(study::apply_to_newton_raphson_followers(sc, c), std::invalid_argument);
  c.r_diag.resize(1);
  EXPECT_EQ(study::apply_to_newton_raphson_followers(sc, c), 1);
}

TEST(TunedFile, BadFilesAreRefusedWithFileAndKey) {
  EXPECT_EQ(error_of("q_diag: [1, 2, 3, 4]\nr_diag: [1]\ngamma: 1\n"),
            "t.yaml: gamma: unknown key (a tuned file holds q_diag and r_diag only)");
  EXPECT_EQ(error_of("q_diag: [1, 2, 3]\nr_diag: [1]\n"), "t.yaml: q_diag: expected a list of 4 numbers");
  EXPECT_EQ(error_of("q_diag: [1, 2, 3, 4]\n"), "t.yaml: r_diag: missing");
  EXPECT_EQ(error_of("q_diag: [1, 2, -3, 4]\nr_diag: [1]\n"), "t.yaml: q_diag[2]: must be > 0, got '-3'");
  EXPECT_EQ(error_of("q_diag: [1, 2, 3, 4]\nr_diag: [1, oops]\n"), "t.yaml: r_diag[1]: expected a number, got 'oops'");
  EXPECT_EQ(error_of("q_diag: [1, 2, 3, 4]\nr_diag: [1e-3x]\n"), "t.yaml: r_diag[0]: expected a number, got '1e-3x'");
  EXPECT_EQ(error_of("q_diag: [1, 2, .inf, 4]\nr_diag: [1]\n"), "t.yaml: q_diag[2]: must be finite, got '.inf'");
  EXPECT_EQ(error_of("- 1\n- 2\n"), "t.yaml: (top level): expected a mapping with q_diag and r_diag");
  EXPECT_THROW((void)study::load_tuned_file(temp_path("does_not_exist.yaml")), study::TunedFileError);
}
