#include "tuned_option.hpp"

#include "upwash/study/noise_covariances.hpp"

#include <stdexcept>

namespace upwash::lab {

void add_tuned_option(CLI::App& cmd, std::string& path) {
  cmd.add_option("--tuned", path,
                 "EKF Q and R from `upwash-lab tune --out FILE`: override nr.q_diag/r_diag of every NR follower");
}

void apply_tuned_file(config::Scenario& scenario, const std::string& path) {
  if (path.empty()) return;
  const study::NoiseCovariances tuned = study::load_tuned_file(path);
  int applied = 0;
  try {
    applied = study::apply_to_newton_raphson_followers(scenario, tuned);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  if (applied == 0)
    throw std::invalid_argument(path + ": the scenario has no Newton-Raphson follower to apply it to");
}

}  // namespace upwash::lab
