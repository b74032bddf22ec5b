// upwash-lab: the offline CLI. Each subcommand lives in its own file and registers itself here.
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace upwash::lab {

/// Adds a subcommand to `app`; its callback runs the command and sets `exit_code`.
void add_wake_command(CLI::App& app, int& exit_code);
void add_map_command(CLI::App& app, int& exit_code);
void add_sim_command(CLI::App& app, int& exit_code);
void add_compare_command(CLI::App& app, int& exit_code);
void add_tune_command(CLI::App& app, int& exit_code);
void add_montecarlo_command(CLI::App& app, int& exit_code);
void add_merge_command(CLI::App& app, int& exit_code);
void add_figures_command(CLI::App& app, int& exit_code);
void add_formation_command(CLI::App& app, int& exit_code);
void add_params_command(CLI::App& app, int& exit_code);
void add_robustness_command(CLI::App& app, int& exit_code);

/// Renders a figure with the matplotlib script `script` (in the lab's plots folder) and `args`.
/// Returns false (after one line on stderr) if Python or matplotlib is missing: data files stay.
bool run_plot(const std::string& script, const std::vector<std::string>& args);

/// Progress on a terminal: "label [###.......]  37 %" redrawn in place on stderr; silent when not a TTY.
class Progress {
 public:
  explicit Progress(std::string label);
  void update(double fraction);
  ~Progress();

 private:
  std::string label_;
  bool tty_;
  int last_pct_ = -1;
};

}  // namespace upwash::lab
