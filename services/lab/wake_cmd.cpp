// upwash-lab wake: induced velocity and coefficients at points read from a CSV.
#include "lab.hpp"
#include "model_options.hpp"

#include "upwash/params/numbers.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace upwash::lab {
namespace {

struct Options {
  std::string points_path;
  ModelSetup model;
};

/// Reads the whole x,y,z file first, so a bad line stops the command before anything is written.
std::vector<Eigen::Vector3d> read_points(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty file (expected header x,y,z)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "x,y,z") throw std::runtime_error(path + ":1: expected header 'x,y,z', got '" + line + "'");
  std::vector<Eigen::Vector3d> points;
  for (int number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::stringstream row(line);
    Eigen::Vector3d p;
    std::string cell;
    int n = 0;
    for (; n < 4 && std::getline(row, cell, ','); ++n) {
      if (n == 3) break;
      try {
        p[n] = params::parse_double(cell);  // refuses trailing characters and non-finite values
      } catch (const std::invalid_argument&) {
        throw std::runtime_error(path + ":" + std::to_string(number) + ": '" + cell + "' is not a number");
      }
    }
    if (n != 3) throw std::runtime_error(path + ":" + std::to_string(number) + ": expected 3 values x,y,z");
    points.push_back(p);
  }
  return points;
}

int run(Options& o) {
  o.model.apply();
  const std::vector<Eigen::Vector3d> points = read_points(o.points_path);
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
