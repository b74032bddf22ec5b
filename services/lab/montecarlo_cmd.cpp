// upwash-lab montecarlo: the paper's Fig. 12 study. Closed-loop NR-ESC runs of a formation from
// random initial positions of its followers (region and checks: common/study/include/upwash/study/montecarlo.hpp).
#include "lab.hpp"
#include "tuned_option.hpp"

#include "upwash/config/scenario.hpp"
#include "upwash/program/paths.hpp"
#include "upwash/study/montecarlo.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace upwash::lab {
namespace {

struct Options {
  std::string scenario_path = (program::data_dir() / "scenarios" / "paper-3uav.yaml").string();
  int runs = 100;
  std::uint64_t seed = 1;
  int threads = 0;
  std::vector<double> y_range_b{1.5, 3.0};
  std::vector<double> z_range_b{-0.2, 0.9};
  std::string cost_model = "table";
  std::string tuned_path;
  bool json = false;
  std::string out_dir;
  bool no_plot = false;
};

/// Keep one path point every this many ticks in --out (0.1 s at 1 kHz): enough for Fig. 12.
constexpr int kPathEveryTicks = 100;

nlohmann::json percentiles_json(const study::Percentiles& p) {
  return {{"p50", p.p50}, {"p90", p.p90}, {"max", p.max}};
}

nlohmann::json summary_json(const config::Scenario& sc, const Options& o, const study::MonteCarloResult& r) {
  const study::MonteCarloSummary& s = r.summary;
  const double b = sc.span_m();
  nlohmann::json followers = nlohmann::json::array();
  for (std::size_t i = 0; i < sc.followers.size(); ++i)
    followers.push_back({{"id", sc.followers[i].id},
                         {"x_b", sc.followers[i].start_m.x() / b},
                         {"optimum_b", {r.optima[i].y_m / b, r.optima[i].z_m / b}}});
  return {{"scenario", sc.name},
          {"runs", s.runs},
          {"converged", s.converged},
          {"envelope_violations", s.envelope_violations},
          {"follower_runs", s.follower_runs},
          {"followers_converged", s.followers_converged},
          {"t_converge_s", percentiles_json(s.t_converge_s)},
          {"final_error_b", percentiles_json(s.final_error_b)},
          {"region_b", {{"y_abs", o.y_range_b}, {"z", o.z_range_b}}},
          {"seed", o.seed},
          {"cost_model", o.cost_model},
          {"followers", followers},
          {"wall_s", r.wall_s}};
}

void write_out(const std::filesystem::path& dir, const nlohmann::json& summary, const study::MonteCarloResult& r,
               double dt_s) {
  std::filesystem::create_directories(dir);
  std::FILE* runs = std::fopen((dir / "runs.csv").c_str(), "w");
  std::FILE* paths = std::fopen((dir / "paths.csv").c_str(), "w");
  if (!runs || !paths) throw std::runtime_error(dir.string() + ": cannot be written");
  std::fprintf(runs,
               "run,follower,start_y_b,start_z_b,converged,t_converge_s,final_y_b,final_z_b,final_error_b,"
               "drag_reduction_pct,envelope_violation_ticks\n");
  std::fprintf(paths, "run,follower,t_s,y_b,z_b\n");
  for (const study::MonteCarloRun& run : r.runs)
    for (const study::MonteCarloFollower& f : run.followers) {
      std::fprintf(runs, "%d,%s,%.6f,%.6f,%d,%.4f,%.6f,%.6f,%.6f,%.3f,%llu\n", run.index, f.id.c_str(), f.start_b.x(),
                   f.start_b.y(), f.converged ? 1 : 0, f.t_converge_s, f.final_b.x(), f.final_b.y(), f.final_error_b,
                   f.drag_reduction_pct, static_cast<unsigned long long>(f.envelope_violation_ticks));
      for (std::size_t k = 0; k < f.path_b.size(); ++k)
        std::fprintf(paths, "%d,%s,%.3f,%.6f,%.6f\n", run.index, f.id.c_str(),
                     static_cast<double>(k * kPathEveryTicks) * dt_s, f.path_b[k].x(), f.path_b[k].y());
    }
  std::fclose(runs);
  std::fclose(paths);
  std::FILE* jf = std::fopen((dir / "montecarlo.json").c_str(), "w");
  if (!jf) throw std::runtime_error(dir.string() + ": cannot be written");
  std::fprintf(jf, "%s\n", summary.dump(2).c_str());
  std::fclose(jf);
}

int run(const Options& o) {
  config::Scenario sc = config::load_scenario(o.scenario_path);
  apply_tuned_file(sc, o.tuned_path);
  if (o.runs < 1) throw std::invalid_argument("--runs must be >= 1");
  if (o.y_range_b.size() != 2 || o.z_range_b.size() != 2)
    throw std::invalid_argument("--y-range and --z-range take two numbers (spans)");
  study::MonteCarloSettings s;
  s.runs = o.runs;
  s.seed = o.seed;
  s.threads = o.threads;
  s.region = {o.y_range_b[0], o.y_range_b[1], o.z_range_b[0], o.z_range_b[1]};
  s.source = study::parse_cost_source(o.cost_model);
  s.path_every_ticks = o.out_dir.empty() ? 0 : kPathEveryTicks;
  const double b = sc.span_m();
  // Every start the region can draw must be a legal start: inside each follower's envelope box.
  for (const config::FollowerSpec& f : sc.followers) {
    const esc::SafetyEnvelope env(f.envelope, sc.dt_s);
    const double side = f.start_m.y() >= 0.0 ? 1.0 : -1.0;
    for (double y : o.y_range_b)
      for (double z : o.z_range_b)
        if (!env.contains(Eigen::Vector2d(side * y * b, z * b)))
          throw std::invalid_argument("start region corner (" + std::to_string(side * y) + " b, " + std::to_string(z) +
                                      " b) lies outside the envelope of " + f.id);
  }
  Progress progress("montecarlo");
  s.progress = [&](int done, int total) { progress.update(static_cast<double>(done) / total); };
  const study::MonteCarloResult result = study::run_monte_carlo(sc, s);
  const nlohmann::json summary = summary_json(sc, o, result);
  if (!o.out_dir.empty()) {
    nlohmann::json full = summary;
    full["per_run"] = nlohmann::json::array();
    for (const study::MonteCarloRun& run : result.runs)
      for (const study::MonteCarloFollower& f : run.followers)
        full["per_run"].push_back({{"run", run.index},
                                   {"follower", f.id},
                                   {"start_b", {f.start_b.x(), f.start_b.y()}},
                                   {"converged", f.converged},
                                   {"t_converge_s", f.t_converge_s},
                                   {"final_error_b", f.final_error_b},
                                   {"envelope_violation_ticks", f.envelope_violation_ticks}});
    write_out(o.out_dir, full, result, sc.dt_s);
    if (!o.no_plot) run_plot("plot_montecarlo.py", {o.out_dir});
  }
  if (o.json) {
    std::printf("%s\n", summary.dump().c_str());
    return 0;
  }
  const study::MonteCarloSummary& m = result.summary;
  std::printf("montecarlo %s: %d runs, seed %llu, cost model %s\n", sc.name.c_str(), m.runs,
              static_cast<unsigned long long>(o.seed), o.cost_model.c_str());
  std::printf(
      "  starts: |y| uniform in [%.2f, %.2f] b, z uniform in [%.2f, %.2f] b, on each follower's side, at its x\n",
      o.y_range_b[0], o.y_range_b[1], o.z_range_b[0], o.z_range_b[1]);
  for (std::size_t i = 0; i < sc.followers.size(); ++i)
    std::printf("  %-12s x = %.2f b, optimum (%.4f b, %.4f b)\n", sc.followers[i].id.c_str(),
                sc.followers[i].start_m.x() / b, result.optima[i].y_m / b, result.optima[i].z_m / b);
  std::printf("converged: %d of %d runs (%d of %d follower runs)\n", m.converged, m.runs, m.followers_converged,
              m.follower_runs);
  std::printf("t_converge [s]: p50 %.2f, p90 %.2f, max %.2f\n", m.t_converge_s.p50, m.t_converge_s.p90,
              m.t_converge_s.max);
  std::printf("final distance from the optimum [b]: p50 %.4f, p90 %.4f, max %.4f\n", m.final_error_b.p50,
              m.final_error_b.p90, m.final_error_b.max);
  std::printf("envelope violations: %d runs\n", m.envelope_violations);
  std::printf("wall %.1f s (%.1f runs / s)\n", result.wall_s, m.runs / result.wall_s);
  return 0;
}

}  // namespace

void add_montecarlo_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "montecarlo",
      "Fig. 12: closed-loop NR-ESC runs of a formation from random follower starts; convergence and envelope");
  cmd->add_option("--scenario", o->scenario_path, "formation scenario YAML")->capture_default_str();
  cmd->add_option("--runs", o->runs, "number of runs")->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the random starts")->capture_default_str();
  cmd->add_option("--threads", o->threads, "worker threads (0 = all cores)")->capture_default_str();
  cmd->add_option("--y-range", o->y_range_b, "|y| range of the starts [spans], on each follower's side")
      ->expected(2)
      ->capture_default_str();
  cmd->add_option("--z-range", o->z_range_b, "z range of the starts [spans]")->expected(2)->capture_default_str();
  cmd->add_option("--model", o->cost_model, "Delta C_D source of the runs: table (fast) or wake (full model)")
      ->capture_default_str();
  add_tuned_option(*cmd, o->tuned_path);
  cmd->add_flag("--json", o->json, "print one JSON object instead of the summary");
  cmd->add_option("--out", o->out_dir, "write runs.csv, paths.csv, montecarlo.json and fig12.png here");
  cmd->add_flag("--no-plot", o->no_plot, "with --out: skip the figure");
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace upwash::lab
