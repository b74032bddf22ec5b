// upwash-lab: wake maps, in-process runs and the controller comparison, offline.
#include "lab.hpp"

#include "upwash/program/version.hpp"

#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"upwash-lab: offline lab of the upwash formation-flight stack (wake model, ESC, simulation)"};
  app.set_version_flag("--version", upwash::program::version_text("upwash-lab"),
                       "print the version, DDS vendor and git revision");
  app.require_subcommand(1);
  int exit_code = 0;
  upwash::lab::add_wake_command(app, exit_code);
  upwash::lab::add_map_command(app, exit_code);
  upwash::lab::add_sim_command(app, exit_code);
  upwash::lab::add_compare_command(app, exit_code);
  upwash::lab::add_tune_command(app, exit_code);
  upwash::lab::add_montecarlo_command(app, exit_code);
  upwash::lab::add_merge_command(app, exit_code);
  upwash::lab::add_figures_command(app, exit_code);
  upwash::lab::add_formation_command(app, exit_code);
  upwash::lab::add_params_command(app, exit_code);
  upwash::lab::add_robustness_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "upwash-lab: " << e.what() << "\n";
    return 1;
  }
  return exit_code;
}
