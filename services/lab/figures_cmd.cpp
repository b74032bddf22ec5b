// upwash-lab figures: every figure of the paper (Figs. 5-12) from this project's own computations,
// in one command; with --scenario, instead the formation figures of any scenarios (`formation`). Each figure comes from the lab command that computes it (map, tune, compare,
// montecarlo), run in this process with its own flags, so a figure here is exactly what a user
// gets from that command; its data and stdout stay under DIR/data/.
#include "lab.hpp"

#include "upwash/aero/wake_model.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace upwash::lab {
namespace {

namespace fs = std::filesystem;

struct Options {
  std::string out_dir;
  int repeats = 3;
  std::uint64_t seed = 1;
  int population = 32;
  int iterations = 15;
  int montecarlo_runs = 40;
  int threads = 0;
  std::vector<std::string> scenarios;  ///< with any: only their formation figures
  std::vector<double> meander;         ///< for those: --leader-meander of `formation`
};

/// Points stdout at a file for its lifetime (the lab commands print their results there).
class StdoutToFile {
 public:
  explicit StdoutToFile(const fs::path& path) {
    std::fflush(stdout);
    std::cout.flush();
    saved_ = dup(STDOUT_FILENO);
    const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (saved_ < 0 || fd < 0) throw std::runtime_error(path.string() + ": cannot be written");
    dup2(fd, STDOUT_FILENO);
    close(fd);
  }
  ~StdoutToFile() {
    std::fflush(stdout);
    std::cout.flush();
    dup2(saved_, STDOUT_FILENO);
    close(saved_);
  }
  StdoutToFile(const StdoutToFile&) = delete;
  StdoutToFile& operator=(const StdoutToFile&) = delete;

 private:
  int saved_ = -1;
};

/// Runs one lab command (e.g. {"map", "--x=-3b", ...}) in this process, its stdout going to `log`.
/// Throws std::runtime_error if it is refused or fails.
void run_lab_command(std::vector<std::string> args, const fs::path& log) {
  CLI::App app{"upwash-lab"};
  app.require_subcommand(1);
  int exit_code = 0;
  add_map_command(app, exit_code);
  add_compare_command(app, exit_code);
  add_tune_command(app, exit_code);
  add_montecarlo_command(app, exit_code);
  add_formation_command(app, exit_code);
  std::string line;
  for (const std::string& a : args) line += (line.empty() ? "" : " ") + a;
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments in reverse order
  try {
    const StdoutToFile redirect(log);
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    throw std::runtime_error("figures: `" + line + "` refused: " + e.what());
  }
  if (exit_code != 0)
    throw std::runtime_error("figures: `" + line + "` failed (exit code " + std::to_string(exit_code) + ")");
}

/// Copies `from` to `to` if it exists (a figure is missing when matplotlib is); returns whether it did.
bool take_figure(const fs::path& from, const fs::path& to) {
  if (!fs::exists(from)) return false;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  return true;
}

int run(const Options& o) {
  if (o.out_dir.empty()) throw std::invalid_argument("--out is required");
  const fs::path out(o.out_dir), data = out / "data";
  fs::create_directories(data);
  const aero::AircraftParams aircraft;
  std::vector<std::string> written, missing;
  const auto figure = [&](const fs::path& from, const std::string& name) {
    (take_figure(from, out / name) ? written : missing).push_back(name);
  };
  const auto step = [](const std::string& what, const std::function<void()>& body) {
    const auto start = std::chrono::steady_clock::now();
    body();
    std::fprintf(stderr, "figures: %-58s %6.1f s\n", what.c_str(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  };
  if (!o.scenarios.empty()) {  // `formation` per scenario: NAME-formation.png, NAME-offsets.png
    for (const std::string& path : o.scenarios) {
      const std::string name = fs::path(path).stem().string() + (o.meander.empty() ? "" : "-meander");
      const fs::path dir = data / ("formation_" + name);
      std::vector<std::string> args{"formation", "--scenario", path, "--out", dir.string()};
      if (!o.meander.empty())
        args.insert(args.end(), {"--leader-meander", std::to_string(o.meander.at(0)), std::to_string(o.meander.at(1))});
      step("formation figures of " + name, [&] { run_lab_command(args, data / ("formation_" + name + ".txt")); });
      figure(dir / "formation.png", name + "-formation.png");
      figure(dir / "offsets.png", name + "-offsets.png");
    }
    for (const std::string& name : written) std::printf("%s\n", (out / name).c_str());
    for (const std::string& name : missing) std::fprintf(stderr, "figures: %s was not drawn\n", name.c_str());
    return missing.empty() ? 0 : 1;
  }
  const std::string threads = std::to_string(o.threads), seed = std::to_string(o.seed);
  const std::string repeats = std::to_string(o.repeats), population = std::to_string(o.population),
                    iterations = std::to_string(o.iterations);

  // Figs. 5 and 6: `map` at several x; fig6 is its own dCL/dCD figure at x = -3b.
  std::vector<std::string> slice_csvs;
  step("fig5, fig6: wake maps at x = -1b, -3b, -5b, -10b", [&] {
    for (const std::string x : {"-1b", "-3b", "-5b", "-10b"}) {
      const fs::path dir = data / ("map_x" + x);
      const bool fig6 = x == "-3b";
      std::vector<std::string> args{"map", "--x=" + x, "--step", fig6 ? "0.02" : "0.05", "--out", dir.string()};
      if (!fig6) args.push_back("--no-plot");
      run_lab_command(args, data / ("map_x" + x + ".json"));
      slice_csvs.push_back((dir / "map.csv").string());
    }
  });
  std::vector<std::string> fig5_args{"fig5", (out / "fig5.png").string(), std::to_string(aircraft.speed_mps)};
  fig5_args.insert(fig5_args.end(), slice_csvs.begin(), slice_csvs.end());
  (run_plot("plot_figures.py", fig5_args) ? written : missing).push_back("fig5.png");
  figure(data / "map_x-3b" / "map.png", "fig6.png");

  // Fig. 7: one IPIO tuning on both starts (its flock); its result tunes figs. 9-12 as in the paper.
  const fs::path tuned = out / "tuned.yaml";
  step("fig7: IPIO tuning on both starts", [&] {
    run_lab_command({"tune", "--algo", "ipio", "--repeats", repeats, "--seed", seed, "--population", population,
                     "--iterations", iterations, "--threads", threads, "--data", (data / "tune_both").string(), "--out",
                     tuned.string(), "--no-plot"},
                    data / "tune_both.txt");
  });
  (run_plot("plot_tuning.py", {"fig7", (data / "tune_both").string(), (out / "fig7.png").string()}) ? written : missing)
      .push_back("fig7.png");

  // Fig. 8: the four optimisers, each start tuned on its own.
  std::vector<std::string> fig8_args{"fig8", (out / "fig8.png").string()};
  for (const std::string start : {"2.4,0.6", "2.6,0.7"}) {
    std::string tag = start;
    std::replace(tag.begin(), tag.end(), ',', '_');
    const fs::path dir = data / ("tune_start_" + tag);
    step("fig8: GA, PSO, PIO, IPIO from (" + start + ")", [&] {
      run_lab_command(
          {"tune", "--compare", "--repeats", repeats, "--seed", seed, "--population", population, "--iterations",
           iterations, "--threads", threads, "--start", start, "--data", dir.string(), "--no-plot", "--no-check"},
          data / ("tune_start_" + tag + ".txt"));
    });
    fig8_args.push_back(dir.string());
  }
  (run_plot("plot_tuning.py", fig8_args) ? written : missing).push_back("fig8.png");

  // Figs. 9-11: `compare` with the tuned Q and R.
  step("fig9-11: three controllers from both starts (full wake model)", [&] {
    run_lab_command({"compare", "--out", (data / "compare").string(), "--tuned", tuned.string()}, data / "compare.txt");
  });
  for (const std::string name : {"fig9.png", "fig10.png", "fig11.png"}) figure(data / "compare" / name, name);

  // Fig. 12: `montecarlo` on the paper's three-UAV formation with the tuned Q and R.
  step("fig12: Monte Carlo, " + std::to_string(o.montecarlo_runs) + " runs of the 3-UAV formation", [&] {
    run_lab_command({"montecarlo", "--runs", std::to_string(o.montecarlo_runs), "--seed", seed, "--threads", threads,
                     "--tuned", tuned.string(), "--out", (data / "montecarlo").string()},
                    data / "montecarlo.txt");
  });
  figure(data / "montecarlo" / "fig12.png", "fig12.png");

  for (const std::string& name : written) std::printf("%s\n", (out / name).c_str());
  for (const std::string& name : missing) std::fprintf(stderr, "figures: %s was not drawn\n", name.c_str());
  return missing.empty() ? 0 : 1;
}

}  // namespace

void add_figures_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("figures", "Figs. 5-12 of the paper as PNG from this project's computations");
  cmd->add_option("--out", o->out_dir, "output folder (figN.png, tuned.yaml, data/)")->required();
  cmd->add_option("--repeats", o->repeats, "tuning repeats per algorithm for figs. 7-8 (the paper: 10)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the tunings and the Monte Carlo starts")->capture_default_str();
  cmd->add_option("--population", o->population, "tuning population (Table 1: 32)")->capture_default_str();
  cmd->add_option("--iterations", o->iterations, "tuning iterations (Table 1: 15)")->capture_default_str();
  cmd->add_option("--montecarlo-runs", o->montecarlo_runs, "Monte Carlo runs for fig. 12")->capture_default_str();
  cmd->add_option("--threads", o->threads, "worker threads (0 = all cores)")->capture_default_str();
  cmd->add_option("--scenario", o->scenarios,
                  "instead of the paper's figures: the formation figures of these scenarios (upwash-lab formation: "
                  "NAME-formation.png, plan and front view with the wake lines; NAME-offsets.png), their data under "
                  "data/formation_NAME");
  cmd->add_option("--leader-meander", o->meander, "with --scenario: AMPLITUDE_B PERIOD_S of the first leader")
      ->expected(2);
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace upwash::lab
