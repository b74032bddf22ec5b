// upwash-lab map: the paper's Fig. 5/6 maps at one x, and the optimum on each side.
#include "lab.hpp"
#include "model_options.hpp"

#include "upwash/config/scenario.hpp"
#include "upwash/sim/optimum.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace upwash::lab {
namespace {

struct Options {
  std::string x_text = "-3b";
  std::string out_dir = "out/map";
  double step_b = 0.02;
  bool no_plot = false;
  ModelSetup model;
};

int run(Options& o) {
  o.model.apply();
  const aero::AircraftParams& a = o.model.aircraft;
  const double b = a.span_m;
  const double x_m = config::parse_length(o.x_text, b);
  if (!(x_m < 0.0)) throw std::invalid_argument("--x " + o.x_text + ": the follower must be behind the leader (x < 0)");
  if (!(o.step_b > 0.0 && o.step_b <= 0.5)) throw std::invalid_argument("--step must be in (0, 0.5] spans");
  const aero::WakeModel model(o.model.wake);

  const std::filesystem::path dir(o.out_dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path csv = dir / "map.csv";
  std::FILE* f = std::fopen(csv.c_str(), "w");
  if (!f) throw std::runtime_error(csv.string() + ": cannot be written");
  std::fprintf(f, "y_b,z_b,V_X,V_Y,V_Z,dCL,dCD\n");
  const int ny = static_cast<int>(std::lround(6.0 / o.step_b)), nz = static_cast<int>(std::lround(2.0 / o.step_b));
  Progress progress("map");
  for (int i = 0; i <= ny; ++i) {
    for (int j = 0; j <= nz; ++j) {
      const double y_b = -3.0 + 6.0 * i / ny, z_b = -1.0 + 2.0 * j / nz;
      const Eigen::Vector3d p(x_m, y_b * b, z_b * b);
      const Eigen::Vector3d v = model.velocity_body(a, p);
      const aero::InducedCoefficients c = model.follower_coefficients(a, a, p);
      std::fprintf(f, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", y_b, z_b, v.x(), v.y(), v.z(), c.delta_cl,
                   c.delta_cd);
    }
    progress.update(static_cast<double>(i + 1) / (ny + 1));
  }
  std::fclose(f);

  nlohmann::json out;
  out["x_b"] = x_m / b;
  out["optimum"] = nlohmann::json::array();
  for (int side : {+1, -1}) {
    const sim::Optimum opt = sim::find_optimum(model, a, a, x_m, side);
    out["optimum"].push_back({{"y_b", opt.y_m / b},
                              {"z_b", opt.z_m / b},
                              {"dCD", opt.delta_cd},
                              {"dCL", opt.delta_cl},
                              {"reduction_pct", opt.reduction_pct}});
  }
  std::FILE* jf = std::fopen((dir / "optimum.json").c_str(), "w");
  if (jf) {
    std::fprintf(jf, "%s\n", out.dump(2).c_str());
    std::fclose(jf);
  }
  if (!o.no_plot) run_plot("plot_map.py", {csv.string(), (dir / "optimum.json").string(), dir.string()});
  std::printf("%s\n", out.dump().c_str());
  return 0;
}

}  // namespace

void add_map_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "map",
      "dCL/dCD and wake-velocity maps over y, z at one x (CSV + PNG), and the optimum per side (JSON on stdout)");
  cmd->add_option("--x", o->x_text, "longitudinal offset, metres or spans ('-3b'; write --x=-3b)")
      ->capture_default_str();
  cmd->add_option("--out", o->out_dir, "output folder for map.csv, optimum.json, map.png, velocity.png")
      ->capture_default_str();
  cmd->add_option("--step", o->step_b, "grid step [spans]")->capture_default_str();
  cmd->add_flag("--no-plot", o->no_plot, "write the CSV only");
  o->model.add_option(*cmd);
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace upwash::lab
