// `--tuned FILE` for the lab's run commands (sim, compare): overrides nr.q_diag and nr.r_diag of
// every Newton-Raphson follower with a file written by `upwash-lab tune --out FILE`.
#pragma once

#include "upwash/config/scenario.hpp"

#include <CLI/CLI.hpp>
#include <string>

namespace upwash::lab {

/// Registers --tuned on `cmd`, storing the path in `path`.
void add_tuned_option(CLI::App& cmd, std::string& path);
/// Applies the tuned file at `path` (no-op when empty) to `scenario`'s Newton-Raphson followers.
/// Throws study::TunedFileError (bad file) or std::invalid_argument (R size does not fit, or no
/// Newton-Raphson follower to apply it to).
void apply_tuned_file(config::Scenario& scenario, const std::string& path);

}  // namespace upwash::lab
