// upwash-lab robustness: every controller under every condition outside the paper's ideal (drag
// noise, a real autopilot, a manoeuvring leader) over Monte Carlo starts; what counts and the
// conditions: common/study/include/upwash/study/robustness.hpp.
#include "lab.hpp"

#include "upwash/config/scenario.hpp"
#include "upwash/study/robustness.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace upwash::lab {
namespace {

struct Options {
  std::string scenario_path;  ///< empty: the built-in paper-single scenario
  int runs = 200;
  std::uint64_t seed = 1;
  int threads = 0;
  double duration_s = 150.0;
  std::vector<std::string> controllers;
  std::vector<std::string> conditions;
  std::string cost_model = "table";
  bool json = false;
  std::string out_dir;
  bool no_plot = false;
};

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json cell_json(const study::RobustnessCell& c) {
  const double n = static_cast<double>(c.runs.size());
  return {{"controller", c.controller},
          {"condition", c.condition},
          {"runs", c.runs.size()},
          {"successes", c.successes},
          {"success_rate", c.successes / n},
          {"converged", c.converged},
          {"t_converge_s", {{"p50", number(c.t_converge_s.p50)}, {"p90", number(c.t_converge_s.p90)}}},
          {"final_error_b", {{"p50", number(c.final_error_b.p50)}, {"p90", number(c.final_error_b.p90)}}},
          {"saving_kept", {{"p50", number(c.saving_kept_p50)}, {"p10", number(c.saving_kept_p10)}}},
          {"envelope_violations", c.violations}};
}

nlohmann::json result_json(const study::RobustnessResult& r, const study::RobustnessSettings& s,
                           const std::string& scenario) {
  nlohmann::json conditions = nlohmann::json::array();
  for (const study::RobustnessCondition& c : r.conditions)
    conditions.push_back({{"name", c.name},
                          {"noise_fraction", c.noise_fraction},
                          {"autopilot", c.autopilot == config::AutopilotKind::Ideal ? "ideal" : "second-order"},
                          {"autopilot_rps", c.autopilot_rps},
                          {"leader", std::string(params::word_of(config::kPathWords, c.path))},
                          {"deadline_s", c.deadline_s}});
  nlohmann::json cells = nlohmann::json::array();
  for (const study::RobustnessCell& c : r.cells) cells.push_back(cell_json(c));
  return {{"scenario", scenario},
          {"runs_per_cell", s.runs},
          {"seed", s.seed},
          {"duration_s", s.duration_s},
          {"radius_b", s.radius_b},
          {"saving_window_s", s.saving_window_s},
          {"min_saving_kept", s.min_saving_kept},
          {"cost_model", std::string(study::to_string(s.source))},
          {"optimum_b", {r.optimum_b.x(), r.optimum_b.y()}},
          {"conditions", conditions},
          {"controllers", r.controllers},
          {"cells", cells},
          {"wall_s", r.wall_s},
          {"follower_ticks", r.follower_ticks}};
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

void print_table(const study::RobustnessResult& r) {
  std::printf("%-13s %-14s %9s %15s %17s %15s %5s\n", "controller", "condition", "success", "t_conv p50/p90 s",
              "final err p50/p90 b", "kept p50/p10", "viol.");
  for (const study::RobustnessCell& c : r.cells) {
    const double n = static_cast<double>(c.runs.size());
    std::printf("%-13s %-14s %4d %3.0f%% %15s %17s %15s %5d\n", c.controller.c_str(), c.condition.c_str(), c.successes,
                100.0 * c.successes / n,
                (fixed(c.t_converge_s.p50, 1) + " / " + fixed(c.t_converge_s.p90, 1)).c_str(),
                (fixed(c.final_error_b.p50, 3) + " / " + fixed(c.final_error_b.p90, 3)).c_str(),
                (fixed(c.saving_kept_p50, 3) + " / " + fixed(c.saving_kept_p10, 3)).c_str(), c.violations);
  }
  const double tps = static_cast<double>(r.follower_ticks) / r.wall_s;
  std::printf("%zu cells, %llu follower ticks in %.1f s wall (%.3g ticks/s)\n", r.cells.size(),
              static_cast<unsigned long long>(r.follower_ticks), r.wall_s, tps);
}

void write_out(const std::filesystem::path& dir, const study::RobustnessResult& r, const nlohmann::json& summary,
               bool no_plot) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "robustness.json") << summary.dump(2) << "\n";
  std::ofstream runs(dir / "runs.csv");
  runs << "controller,condition,run,start_y_b,start_z_b,converged,t_converge_s,final_error_b,saving_kept,success,"
          "violated_envelope\n";
  std::ofstream paths(dir / "paths.csv");
  paths << "controller,condition,run,t_s,y_b,z_b\n";
  for (const study::RobustnessCell& c : r.cells)
    for (const study::RobustnessRun& x : c.runs) {
      runs << c.controller << ',' << c.condition << ',' << x.index << ',' << x.start_b.x() << ',' << x.start_b.y()
           << ',' << x.converged << ',' << x.t_converge_s << ',' << x.final_error_b << ',' << x.saving_kept << ','
           << x.success << ',' << x.violated_envelope << '\n';
      for (const Eigen::Vector3d& p : x.centre_path)
        paths << c.controller << ',' << c.condition << ',' << x.index << ',' << p.x() << ',' << p.y() << ',' << p.z()
              << '\n';
    }
  runs.close();
  paths.close();
  if (!no_plot) (void)run_plot("plot_robustness.py", {dir.string()});
}

int run(const Options& o) {
  const config::Scenario base =
      o.scenario_path.empty() ? config::paper_single_scenario() : config::load_scenario(o.scenario_path);
  study::RobustnessSettings s;
  s.runs = o.runs;
  s.seed = o.seed;
  s.threads = o.threads;
  s.duration_s = o.duration_s;
  s.controllers = o.controllers;
  s.source = study::parse_cost_source(o.cost_model);
  if (!o.conditions.empty()) {
    const std::vector<study::RobustnessCondition> all = study::default_conditions();
    for (const std::string& name : o.conditions) {
      bool found = false;
      for (const study::RobustnessCondition& c : all)
        if (c.name == name) {
          s.conditions.push_back(c);
          found = true;
        }
      if (!found) {
        std::string valid;
        for (const study::RobustnessCondition& c : all) valid += (valid.empty() ? "" : ", ") + c.name;
        throw std::invalid_argument("--conditions: unknown condition '" + name + "' (valid: " + valid + ")");
      }
    }
  }
  Progress progress("robustness");
  s.progress = [&](int done, int total) { progress.update(static_cast<double>(done) / total); };
  const study::RobustnessResult r = study::run_robustness(base, s);
  const nlohmann::json summary = result_json(r, s, base.name);
  if (o.json)
    std::cout << summary.dump(2) << "\n";
  else
    print_table(r);
  if (!o.out_dir.empty()) write_out(o.out_dir, r, summary, o.no_plot);
  return 0;
}

}  // namespace

void add_robustness_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "robustness",
      "The controllers outside the ideal (docs/RESULTS.md, Robustness): every controller x every condition "
      "(noise, autopilot, meander, turn) over random starts: success rate, convergence time, final error, "
      "saving kept, envelope violations");
  cmd->add_option("--scenario", o->scenario_path,
                  "base scenario: one leader, followers behind it, their controllers' parameters (default: paper-single)");
  cmd->add_option("--runs", o->runs, "runs per controller and condition")->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the starts and the noise streams")->capture_default_str();
  cmd->add_option("--threads", o->threads, "worker threads (0 = all cores)")->capture_default_str();
  cmd->add_option("--duration", o->duration_s, "run length [s]")->capture_default_str();
  cmd->add_option("--controllers", o->controllers, "controllers to study (default: every registered one)");
  cmd->add_option("--conditions", o->conditions,
                  "conditions to study (default: ideal noise-0.1% noise-1% noise-10% ap1-noise-1% turn-noise-1%)");
  cmd->add_option("--model", o->cost_model, "Delta C_D source: table (fast) or wake (the full model)")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print one JSON object instead of the table");
  cmd->add_option("--out", o->out_dir,
                  "write robustness.json, runs.csv, paths.csv and the figures robustness_success.png, "
                  "robustness_paths.png here");
  cmd->add_flag("--no-plot", o->no_plot, "with --out: skip the figures");
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace upwash::lab
