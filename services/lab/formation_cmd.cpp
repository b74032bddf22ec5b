// upwash-lab formation: the science of one formation run. Runs the scenario in this process (as
// `sim` does, run folder and all), then reports per follower its depth, its saving of its own
// induced drag, its own optimum's saving (the others where they end), whether and when it
// converged; the formation's total; the joint optimum (sim::find_joint_optimum, started from the
// ESCs' end formation and from the individual optima) against the ESCs' end; and, for string
// stability, each follower's peak distance from its own optimum after --settle-s. Writes
// formation.json and offsets.csv and draws formation.png (plan and front view with the wake
// lines) and offsets.png (each follower's offset over time).
#include "lab.hpp"
#include "tuned_option.hpp"

#include "upwash/config/scenario.hpp"
#include "upwash/sim/formation_optimum.hpp"
#include "upwash/sim/formation_sim.hpp"
#include "upwash/sim/run_folder.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <unistd.h>

namespace upwash::lab {
namespace {

struct Options {
  std::string scenario_path;
  std::string out_dir = "out/formation";
  std::vector<double> meander;  ///< {amplitude [spans], period [s]} of the first leader, or empty
  double settle_s = 10.0;
  bool no_plot = false;
  std::string tuned_path;
};

/// Writes the run folder and keeps every aircraft's last pose (member order).
class EndPoses final : public sim::RunObserver {
 public:
  EndPoses(const config::Scenario& sc, sim::RunFolderWriter& writer) : scenario_(sc), writer_(writer) {
    poses_.resize(sc.members());
  }
  void on_pose(const sim::PoseRecord& r) override {
    writer_.on_pose(r);
    poses_.at(static_cast<std::size_t>(scenario_.find_member(r.id))) = {r.position_m, r.yaw_rad};
  }
  void on_sample(const sim::SampleRecord& r) override { writer_.on_sample(r); }
  void on_command(const sim::CommandRecord& r) override { writer_.on_command(r); }
  void on_esc_state(const sim::EscStateRecord& r) override { writer_.on_esc_state(r); }
  const std::vector<aero::AircraftPose>& poses() const { return poses_; }

 private:
  const config::Scenario& scenario_;
  sim::RunFolderWriter& writer_;
  std::vector<aero::AircraftPose> poses_;
};

int run(const Options& o) {
  config::Scenario sc = config::load_scenario(o.scenario_path);
  apply_tuned_file(sc, o.tuned_path);
  if (!o.meander.empty()) {
    if (o.meander.size() != 2) throw std::invalid_argument("--leader-meander takes AMPLITUDE_B PERIOD_S");
    sc.leaders.front().path = config::PathKind::Meander;
    sc.leaders.front().meander_amplitude_m = o.meander[0] * sc.span_m();
    sc.leaders.front().meander_period_s = o.meander[1];
    // Checked as a file would be (the separation rules at load).
    sc = config::parse_scenario(config::to_yaml(sc), o.scenario_path + " with --leader-meander");
  }
  const double b = sc.span_m();
  const std::filesystem::path dir(o.out_dir);
  sim::RunFolderWriter writer(dir, sc);
  EndPoses end(sc, writer);
  Progress progress("formation " + sc.name);
  sim::RunOptions run_options;
  run_options.observer = &end;
  run_options.tally.keep_tracks = true;
  run_options.progress = [&](std::uint64_t k, std::uint64_t n) {
    progress.update(static_cast<double>(k) / static_cast<double>(n));
  };
  const sim::RunResult result = sim::run_scenario(sc, run_options);
  writer.close();
  sim::write_summary(dir, "in-process", {{"upwash-lab", static_cast<long>(getpid()), 0}}, sc, result);

  const aero::WakeModel model(sc.wake);
  const std::size_t n = sc.followers.size();
  sim::FollowerOffsets esc_end, own;
  for (const sim::FollowerResult& r : result.followers) {
    esc_end.emplace_back(r.final_offset_b.y() * b, r.final_offset_b.z() * b);
    own.emplace_back(r.optimum.y_m, r.optimum.z_m);
  }
  const sim::FormationDrag at_end = sim::formation_drag(model, sc, end.poses(), esc_end);
  const sim::FormationOptimum joint = sim::find_joint_optimum(model, sc, end.poses(), {esc_end, own});
  const std::vector<aero::AircraftPose> joint_poses = sim::formation_poses(sc, end.poses(), joint.offsets_m);

  nlohmann::json j;
  j["scenario"] = sc.name;
  j["span_m"] = b;
  j["duration_s"] = sc.duration_s;
  j["settle_s"] = o.settle_s;
  j["leader_meander"] = o.meander;
  double t_all = 0.0;
  bool all_converged = n > 0;
  std::ofstream csv(dir / "offsets.csv");
  csv << "t,id,y_b,z_b\n";
  for (std::size_t i = 0; i < n; ++i) {
    const sim::FollowerResult& r = result.followers[i];
    double peak_b = 0.0;
    for (std::size_t k = 0; k < r.track.size(); ++k) {
      const sim::TrackPoint& p = r.track[k];
      if (p.t_s >= o.settle_s)
        peak_b = std::max(peak_b, (p.position_m - Eigen::Vector2d(r.optimum.y_m, r.optimum.z_m)).norm() / b);
      if (k % 10 == 0) {
        char line[160];
        std::snprintf(line, sizeof line, "%.3f,%s,%.6f,%.6f\n", p.t_s, r.id.c_str(), p.position_m.x() / b,
                      p.position_m.y() / b);
        csv << line;
      }
    }
    all_converged = all_converged && r.metrics.converged;
    t_all = std::max(t_all, r.metrics.t_converge_s);
    const std::size_t m = sc.follower_member(i);
    j["followers"].push_back({
        {"id", r.id},
        {"follows", sc.followers[i].follows},
        {"depth", sim::follower_depth(sc, i)},
        {"saving_pct", r.drag_reduction_pct},
        {"optimum_saving_pct", r.optimum.reduction_pct},
        {"converged", r.metrics.converged},
        {"t_converge_s", r.metrics.t_converge_s},
        {"end_b", {esc_end[i].x() / b, esc_end[i].y() / b}},
        {"own_optimum_b", {r.optimum.y_m / b, r.optimum.z_m / b}},
        {"end_saving_pct", -100.0 * at_end.delta_cd[i] / sc.followers[i].aircraft.own_induced_drag()},
        {"joint_b", {joint.offsets_m[i].x() / b, joint.offsets_m[i].y() / b}},
        {"joint_saving_pct", -100.0 * joint.drag.delta_cd[i] / sc.followers[i].aircraft.own_induced_drag()},
        {"end_to_joint_b", (esc_end[i] - joint.offsets_m[i]).norm() / b},
        {"peak_error_after_settle_b", peak_b},
        {"end_world_m", {end.poses()[m].position_m.x(), end.poses()[m].position_m.y(), end.poses()[m].position_m.z()}},
        {"joint_world_m",
         {joint_poses[m].position_m.x(), joint_poses[m].position_m.y(), joint_poses[m].position_m.z()}},
    });
  }
  for (std::size_t m = 0; m < sc.leaders.size(); ++m)
    j["leaders"].push_back({{"id", sc.leaders[m].id},
                            {"end_world_m",
                             {end.poses()[m].position_m.x(), end.poses()[m].position_m.y(),
                              end.poses()[m].position_m.z()}}});
  j["all_converged"] = all_converged;
  j["t_all_converged_s"] = all_converged ? t_all : -1.0;
  j["end_total_saving_pct"] = at_end.total_saving_pct;
  j["joint_total_saving_pct"] = joint.drag.total_saving_pct;
  std::ofstream(dir / "formation.json") << j.dump(2) << "\n";

  std::printf("%s: %zu aircraft, %zu followers, %.0f s%s\n", sc.name.c_str(), sc.members(), n, sc.duration_s,
              o.meander.empty() ? "" : " (leader meandering)");
  std::printf("%-8s %-8s %5s %8s %8s %5s %7s %14s %14s %8s %8s %9s\n", "follower", "follows", "depth", "saving%",
              "opt%", "conv", "t_conv", "end (y,z) b", "joint (y,z) b", "dist b", "joint%", "peak b");
  for (const nlohmann::json& f : j["followers"]) {
    std::printf("%-8s %-8s %5d %8.2f %8.2f %5s %7.2f (%5.3f,%5.3f) (%5.3f,%5.3f) %8.4f %8.2f %9.4f\n",
                f["id"].get<std::string>().c_str(), f["follows"].get<std::string>().c_str(), f["depth"].get<int>(),
                f["saving_pct"].get<double>(), f["optimum_saving_pct"].get<double>(),
                f["converged"].get<bool>() ? "yes" : "no", f["t_converge_s"].get<double>(),
                f["end_b"][0].get<double>(), f["end_b"][1].get<double>(), f["joint_b"][0].get<double>(),
                f["joint_b"][1].get<double>(), f["end_to_joint_b"].get<double>(),
                f["joint_saving_pct"].get<double>(), f["peak_error_after_settle_b"].get<double>());
  }
  std::printf("formation total saving: ESC end %.2f %%, joint optimum %.2f %%; every follower converged: %s",
              at_end.total_saving_pct, joint.drag.total_saving_pct, all_converged ? "yes" : "no");
  if (all_converged) std::printf(" (by %.2f s)", t_all);
  std::printf("\n");
  if (!o.no_plot) run_plot("plot_formation.py", {dir.string()});
  return 0;
}

}  // namespace

void add_formation_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "formation",
      "A formation's science: per-follower savings and convergence, the joint optimum against the ESCs' end, "
      "string stability, figures");
  cmd->add_option("--scenario", o->scenario_path, "scenario YAML (deploy/scenarios/*.yaml)")->required();
  cmd->add_option("--out", o->out_dir,
                  "run folder plus formation.json, offsets.csv, formation.png, offsets.png")
      ->capture_default_str();
  cmd->add_option("--leader-meander", o->meander,
                  "fly the first leader's meander: AMPLITUDE_B PERIOD_S (e.g. 0.2 40; string stability)")
      ->expected(2);
  cmd->add_option("--settle-s", o->settle_s,
                  "peak distance from each follower's own optimum is taken over t >= this [s]")
      ->capture_default_str();
  cmd->add_flag("--no-plot", o->no_plot, "skip the figures");
  add_tuned_option(*cmd, o->tuned_path);
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace upwash::lab
