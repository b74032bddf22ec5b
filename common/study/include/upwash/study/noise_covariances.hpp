// The Newton-Raphson ESC's EKF noise covariances Q and R as a tuned result: what `upwash-lab tune
// --out FILE` writes and `sim --tuned FILE` / `compare --tuned FILE` read.
//
// The file is exactly the mapping a scenario accepts under a follower's `nr:` key, so it can be
// pasted there as it is:
//   # comments (provenance)
//   q_diag: [1e-09, 1e-09, 1e-13, 1e-13]
//   r_diag: [1e-17, ...]          # 1 entry (every row) or one per delayed difference
// No other key is accepted: a file that said more than Q and R would be silently half-applied.
#pragma once

#include "upwash/config/scenario.hpp"

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

namespace upwash::study {

/// Q (per tick) and R (per delayed-difference row) of the Newton-Raphson ESC's EKF.
struct NoiseCovariances {
  Eigen::Vector4d q_diag = Eigen::Vector4d::Zero();  ///< [g1, g2 (1/m)^2, H11, H22 (1/m^2)^2]
  std::vector<double> r_diag;                        ///< [Delta C_D^2]; 1 entry or one per difference
  bool operator==(const NoiseCovariances&) const = default;
};

/// A refused tuned file: what() is "FILE: KEY: REASON" (one line).
class TunedFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The YAML text of a tuned file: `comment` lines (may be empty, each prefixed "# ") then q_diag
/// and r_diag, every number with 17 significant digits so that reading it back is exact.
std::string to_tuned_yaml(const NoiseCovariances& covariances, const std::string& comment = {});
/// Parses tuned-file text; `source` names it in errors. Q, R entries must be finite and > 0.
/// Throws TunedFileError.
NoiseCovariances parse_tuned_yaml(const std::string& yaml_text, const std::string& source);
/// Writes to_tuned_yaml(...) to `path`. Throws std::runtime_error if it cannot be written.
void save_tuned_file(const std::string& path, const NoiseCovariances& covariances, const std::string& comment = {});
/// Reads and validates a tuned file. Throws TunedFileError.
NoiseCovariances load_tuned_file(const std::string& path);

/// Overrides nr.q_diag and nr.r_diag of every Newton-Raphson follower of `scenario`; returns how
/// many it changed. Throws std::invalid_argument if r_diag has neither 1 nor nr.differences
/// entries for one of them.
int apply_to_newton_raphson_followers(config::Scenario& scenario, const NoiseCovariances& covariances);

}  // namespace upwash::study
