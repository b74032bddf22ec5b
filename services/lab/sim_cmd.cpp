// upwash-lab sim: one in-process closed-loop run of a scenario, written as a run folder.
#include "lab.hpp"
#include "tuned_option.hpp"

#include "upwash/config/scenario.hpp"
#include "upwash/sim/formation_sim.hpp"
#include "upwash/sim/run_folder.hpp"

#include <iostream>
#include <stdexcept>
#include <unistd.h>

namespace upwash::lab {
namespace {

struct Options {
  std::string scenario_path;
  std::string out_dir = "out/sim";
  bool no_plot = false;
  std::string tuned_path;
};

int run(const Options& o) {
  config::Scenario sc = config::load_scenario(o.scenario_path);
  apply_tuned_file(sc, o.tuned_path);
  sim::RunOptions run_options;
  try {
    sim::check_tracks_fit(sc, run_options.tally);  // before the run folder is made
  } catch (const std::length_error& e) {
    throw std::runtime_error(o.scenario_path + ": " + e.what());
  }
  const std::filesystem::path dir(o.out_dir);
  sim::RunFolderWriter writer(dir, sc);
  Progress progress("sim " + sc.name);
  run_options.observer = &writer;
  run_options.progress = [&](std::uint64_t k, std::uint64_t n) {
    progress.update(static_cast<double>(k) / static_cast<double>(n));
  };
  const sim::RunResult result = sim::run_scenario(sc, run_options);
  writer.close();
  sim::write_summary(dir, "in-process", {{"upwash-lab", static_cast<long>(getpid()), 0}}, sc, result);
  if (!o.no_plot) run_plot("plot_run.py", {dir.string()});
  std::cout << sim::summary_table(sc, result);
  return 0;
}

}  // namespace

void add_sim_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("sim", "In-process closed-loop run of a scenario (any leaders and followers)");
  cmd->add_option("--scenario", o->scenario_path, "scenario YAML (deploy/scenarios/*.yaml)")->required();
  cmd->add_option("--out", o->out_dir,
                  "run folder: scenario.yaml, poses.csv, drag_samples.csv, esc_*.csv, summary.json")
      ->capture_default_str();
  cmd->add_flag("--no-plot", o->no_plot, "skip the trajectory figure");
  add_tuned_option(*cmd, o->tuned_path);
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace upwash::lab
