// upwash-lab wake: induced velocity and coefficients at points read from a CSV.
#include "lab.hpp"
#include "model_options.hpp"
#include "points_csv.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace upwash::lab {
namespace {

struct Options {
  std::string points_path;
  ModelSetup model;
};

int run(Options& o) {
  o.model.apply();
  std::ifstream in(o.points_path);
  if (!in) throw std::runtime_error(o.points_path + ": cannot be read");
  const std::vector<Eigen::Vector3d> points = parse_points_csv(in, o.points_path);
  const aero::WakeModel model(o.model.wake);
  const aero::AircraftParams& a = o.model.aircraft;
  std::printf("x,y,z,V_X,V_Y,V_Z,dCL,dCD\n");
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d v = model.velocity_body(a, p);
    const aero::InducedCoefficients c = model.follower_coefficients(a, a, p);
    std::printf("%.15g,%.15g,%.15g,%.15g,%.15g,%.15g,%.15g,%.15g\n", p.x(), p.y(), p.z(), v.x(), v.y(), v.z(),
                c.delta_cl, c.delta_cd);
  }
  return 0;
}

}  // namespace

void add_wake_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "wake", "Induced velocity (leader wind axes, m/s) and follower dCL, dCD at points x,y,z (m, leader body frame)");
  cmd->add_option("--points", o->points_path, "CSV with header x,y,z (metres; follower quarter-chord midpoint)")
      ->required();
  o->model.add_option(*cmd);
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace upwash::lab
