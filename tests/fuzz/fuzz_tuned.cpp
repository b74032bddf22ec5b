// libFuzzer: the tuned-result file of `upwash-lab tune --out` (study::parse_tuned_yaml), and its
// application to the paper's followers. Any text is refused (TunedFileError, or
// std::invalid_argument when R does not fit the followers) or accepted with every covariance
// finite and > 0. Anything else is a finding.
#include "upwash/config/scenario.hpp"
#include "upwash/study/noise_covariances.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  upwash::study::NoiseCovariances tuned;
  try {
    tuned = upwash::study::parse_tuned_yaml(text, "fuzz.yaml");
  } catch (const upwash::study::TunedFileError&) {
    return 0;
  }
  bool positive = !tuned.r_diag.empty() && (tuned.q_diag.array() > 0.0).all() && tuned.q_diag.allFinite();
  for (double r : tuned.r_diag) positive = positive && r > 0.0 && std::isfinite(r);
  if (!positive) {
    std::fprintf(stderr, "accepted a tuned file with a covariance not finite and > 0\n");
    std::abort();
  }
  static const upwash::config::Scenario paper = upwash::config::parse_scenario(
      "name: fuzz\nfollowers:\n  - start: [-3b, 2.4b, 0.6b]\n  - start: [-3b, -2.6b, 0.7b]\n", "paper.yaml");
  upwash::config::Scenario scenario = paper;
  try {
    upwash::study::apply_to_newton_raphson_followers(scenario, tuned);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
