// upwash-lab compare: the paper's Fig. 9-11 experiment, the three controllers from the same starts.
#include "lab.hpp"
#include "tuned_option.hpp"

#include "upwash/config/scenario.hpp"
#include "upwash/sim/formation_sim.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <future>
#include <iostream>

namespace upwash::lab {
namespace {

struct Options {
  std::string scenario_path;  // empty: the built-in paper-single scenario
  bool json = false;
  std::string out_dir;  // optional: per-run time series for the figures
  bool no_plot = false;
  std::string tuned_path;
};

/// Keeps every 10th tick of position, command and estimate, for the figures.
class SeriesRecorder final : public sim::RunObserver {
 public:
  void on_sample(const sim::SampleRecord& r) override {
    if (r.tick % 10 != 0) return;
    Row row;
    row.t = r.t_s;
    row.y = r.relative_m.y();
    row.z = r.relative_m.z();
    rows_.push_back(row);
  }
  void on_command(const sim::CommandRecord& r) override {
    if ((r.tick - 1) % 10 == 0) rows_.back().command = r.command_m;
  }
  void on_esc_state(const sim::EscStateRecord& r) override {
    if (r.tick % 10 == 0) rows_.back().estimate = r.estimate;
  }
  void write(const std::filesystem::path& path) const {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (!f) throw std::runtime_error(path.string() + ": cannot be written");
    std::fprintf(f, "t,y,z,cmd_y,cmd_z,centre_y,centre_z,g1,g2,h11,h22,p11,p22,p33,p44\n");
    for (const Row& r : rows_) {
      const esc::Estimate& e = r.estimate;
      std::fprintf(f, "%.6g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g\n", r.t, r.y,
                   r.z, r.command.x(), r.command.y(), e.centre_m.x(), e.centre_m.y(), e.state[0], e.state[1],
                   e.state[2], e.state[3], e.covariance[0], e.covariance[1], e.covariance[2], e.covariance[3]);
    }
    std::fclose(f);
  }

 private:
  struct Row {
    double t = 0.0, y = 0.0, z = 0.0;
    Eigen::Vector2d command{0.0, 0.0};
    esc::Estimate estimate;
  };
  std::vector<Row> rows_;
};

struct RunOut {
  sim::FollowerResult result;
  SeriesRecorder series;
};

RunOut run_one(config::Scenario sc, const Eigen::Vector2d& start_b, const std::string& controller) {
  const double b = sc.span_m();
  sc.followers.resize(1);
  config::FollowerSpec& f = sc.followers[0];
  f.start_m = Eigen::Vector3d(f.start_m.x(), start_b.x() * b, start_b.y() * b);
  f.envelope = config::default_envelope(f.start_m, b);
  f.controller.choose(controller);
  RunOut out;
  sim::RunOptions options;
  options.observer = &out.series;
  out.result = sim::run_scenario(sc, options).followers.front();
  return out;
}

nlohmann::json metrics_json(const sim::FollowerResult& r) {
  const sim::ConvergenceMetrics& m = r.metrics;
  return {{"converged", m.converged},
          {"t_converge_s", m.t_converge_s},
          {"final_b", {m.final_b.x(), m.final_b.y()}},
          {"final_error_b", m.final_error_b},
          {"overshoot_b", m.overshoot_b},
          {"max_step_b", m.max_step_b},
          {"total_variation_b", m.total_variation_b},
          {"drag_reduction_pct", r.drag_reduction_pct}};
}

int run(const Options& o) {
  config::Scenario sc =
      o.scenario_path.empty() ? config::paper_single_scenario() : config::load_scenario(o.scenario_path);
  apply_tuned_file(sc, o.tuned_path);
  const double b = sc.span_m();
  const auto& starts = config::paper_starts_b();
  std::vector<std::future<RunOut>> jobs;
  for (const Eigen::Vector2d& s : starts)
    for (const esc::ControllerType& type : esc::controller_types())
      jobs.push_back(std::async(std::launch::async, run_one, sc, s, type.word));

  nlohmann::json out;
  out["scenario"] = sc.name;
  out["runs"] = nlohmann::json::array();
  std::string table;
  char line[256];
  std::size_t job = 0;
  for (const Eigen::Vector2d& s : starts) {
    nlohmann::json entry;
    entry["start_b"] = {s.x(), s.y()};
    std::snprintf(line, sizeof line, "start (y, z) = (%.2f b, %.2f b) at x = %.2f b\n", s.x(), s.y(),
                  sc.followers[0].start_m.x() / b);
    table += line;
    std::snprintf(line, sizeof line, "  %-13s %-9s %9s %17s %11s %12s %11s %9s\n", "controller", "converged",
                  "t_conv[s]", "final (y,z) [b]", "overshoot", "max step[b]", "total var", "saved[%]");
    table += line;
    for (const esc::ControllerType& type : esc::controller_types()) {
      const std::string& name = type.word;
      RunOut r = jobs[job++].get();
      if (!o.out_dir.empty()) {
        std::filesystem::create_directories(o.out_dir);
        char file[128];
        std::snprintf(file, sizeof file, "compare_%.1f_%.1f_%s.csv", s.x(), s.y(), name.c_str());
        r.series.write(std::filesystem::path(o.out_dir) / file);
      }
      const sim::ConvergenceMetrics& m = r.result.metrics;
      entry[name] = metrics_json(r.result);
      entry["optimum_b"] = {r.result.optimum.y_m / b, r.result.optimum.z_m / b};
      std::snprintf(line, sizeof line, "  %-13s %-9s %9.2f   (%6.3f, %5.3f) %11.4f %12.5f %11.3f %9.1f\n", name.c_str(),
                    m.converged ? "yes" : "no", m.t_converge_s, m.final_b.x(), m.final_b.y(), m.overshoot_b,
                    m.max_step_b, m.total_variation_b, r.result.drag_reduction_pct);
      table += line;
    }
    std::snprintf(line, sizeof line, "  optimum (global search): (%.4f b, %.4f b)\n\n",
                  entry["optimum_b"][0].get<double>(), entry["optimum_b"][1].get<double>());
    table += line;
    out["runs"].push_back(entry);
  }
  if (!o.out_dir.empty()) {
    std::FILE* jf = std::fopen((std::filesystem::path(o.out_dir) / "compare.json").c_str(), "w");
    if (jf) {
      std::fprintf(jf, "%s\n", out.dump(2).c_str());
      std::fclose(jf);
    }
    if (!o.no_plot) run_plot("plot_compare.py", {o.out_dir});
  }
  if (o.json)
    std::printf("%s\n", out.dump().c_str());
  else
    std::printf("%s", table.c_str());
  return 0;
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Fig. 9-11: NR-ESC vs classic EKF ESC vs perturbation ESC from (2.4b, 0.6b) and (2.6b, 0.7b)");
  cmd->add_option("--scenario", o->scenario_path, "scenario YAML whose first follower is used (default: paper-single)");
  cmd->add_flag("--json", o->json, "print one JSON object instead of the table");
  cmd->add_option("--out", o->out_dir, "also write per-run time series (CSV) and figures here");
  cmd->add_flag("--no-plot", o->no_plot, "with --out: skip the figures");
  add_tuned_option(*cmd, o->tuned_path);
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace upwash::lab
