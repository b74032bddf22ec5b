#include "upwash/sim/run_folder.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace upwash::sim {

namespace {

/// A CSV file of the run folder: created with its header line, closed once.
struct CsvFile {
  CsvFile(const std::filesystem::path& path, const char* header) : handle(std::fopen(path.c_str(), "w")) {
    if (!handle) throw std::runtime_error(path.string() + ": cannot be written");
    std::fprintf(handle, "%s\n", header);
  }
  ~CsvFile() { close(); }
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  void close() {
    if (handle) std::fclose(handle);
    handle = nullptr;
  }
  std::FILE* handle;
};

}  // namespace

struct RunFolderWriter::File : CsvFile {
  using CsvFile::CsvFile;
};

RunFolderWriter::RunFolderWriter(const std::filesystem::path& dir, const config::Scenario& scenario, RunKind kind) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot be created: " + ec.message());
  std::ofstream(dir / "scenario.yaml") << config::to_yaml(scenario);
  poses_ = std::make_unique<File>(dir / "poses.csv", "tick,t,id,x,y,z,yaw");
  samples_ =
      std::make_unique<File>(dir / "drag_samples.csv", "tick,t,id,rel_x,rel_y,rel_z,cost,delta_cd_true,delta_cl");
  commands_ = std::make_unique<File>(dir / "esc_commands.csv", "tick,id,rel_y,rel_z");
  states_ = std::make_unique<File>(dir / "esc_state.csv", "tick,id,centre_y,centre_z,g1,g2,h11,h22,p11,p22,p33,p44");
  if (kind == RunKind::Distributed)
    replies_ =
        std::make_unique<File>(dir / "drag_replies.csv", "tick,follower_id,request_id,delta_cl,delta_cd,status,shard");
}

RunFolderWriter::~RunFolderWriter() = default;

void RunFolderWriter::on_pose(const PoseRecord& r) {
  std::fprintf(poses_->handle, "%llu,%.17g,%s,%.17g,%.17g,%.17g,%.17g\n", static_cast<unsigned long long>(r.tick),
               r.t_s, r.id.c_str(), r.position_m.x(), r.position_m.y(), r.position_m.z(), r.yaw_rad);
}

void RunFolderWriter::on_sample(const SampleRecord& r) {
  std::fprintf(samples_->handle, "%llu,%.17g,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
               static_cast<unsigned long long>(r.tick), r.t_s, r.id.c_str(), r.relative_m.x(), r.relative_m.y(),
               r.relative_m.z(), r.cost, r.delta_cd_true, r.delta_cl);
}

void RunFolderWriter::on_command(const CommandRecord& r) {
  std::fprintf(commands_->handle, "%llu,%s,%.17g,%.17g\n", static_cast<unsigned long long>(r.tick), r.id.c_str(),
               r.command_m.x(), r.command_m.y());
}

void RunFolderWriter::on_esc_state(const EscStateRecord& r) {
  const esc::Estimate& e = r.estimate;
  std::fprintf(states_->handle, "%llu,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
               static_cast<unsigned long long>(r.tick), r.id.c_str(), e.centre_m.x(), e.centre_m.y(), e.state[0],
               e.state[1], e.state[2], e.state[3], e.covariance[0], e.covariance[1], e.covariance[2], e.covariance[3]);
}

void RunFolderWriter::on_reply(const ReplyRecord& r) {
  if (!replies_) throw std::logic_error("RunFolderWriter::on_reply: an in-process run folder has no drag replies");
  std::fprintf(replies_->handle, "%llu,%s,%llu,%.17g,%.17g,%d,%d\n", static_cast<unsigned long long>(r.tick),
               r.follower_id.c_str(), static_cast<unsigned long long>(r.request_id), r.delta_cl, r.delta_cd, r.status,
               r.shard);
}

void RunFolderWriter::close() {
  for (File* f : {poses_.get(), samples_.get(), commands_.get(), states_.get(), replies_.get()})
    if (f) f->close();
}

void write_aircraft(const std::filesystem::path& dir, const std::vector<AircraftRecord>& aircraft) {
  CsvFile file(dir / "aircraft.csv", "id,role,leader_id,span_m,area_m2,speed_mps,alpha_rad,lift_coefficient,oswald");
  for (const AircraftRecord& a : aircraft) {
    const aero::AircraftParams& p = a.aircraft;
    std::fprintf(file.handle, "%s,%s,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", a.id.c_str(),
                 a.leader ? "leader" : "follower", a.leader_id.c_str(), p.span_m, p.area_m2, p.speed_mps, p.alpha_rad,
                 p.lift_coefficient, p.oswald);
  }
}

void write_summary(const std::filesystem::path& dir, const std::string& vendor,
                   const std::vector<ProcessRecord>& processes, const config::Scenario& sc, const RunResult& result) {
  nlohmann::json j;
  j["scenario"] = sc.name;
  j["vendor"] = vendor;
  j["ticks"] = result.ticks;
  j["dt_s"] = sc.dt_s;
  j["processes"] = nlohmann::json::array();
  for (const ProcessRecord& p : processes)
    j["processes"].push_back({{"name", p.name}, {"pid", p.pid}, {"exit_code", p.exit_code}});
  const double b = sc.span_m();
  j["followers"] = nlohmann::json::object();
  for (const FollowerResult& f : result.followers) {
    const ConvergenceMetrics& m = f.metrics;
    j["followers"][f.id] = {
        {"converged", m.converged},
        {"t_converge_s", m.t_converge_s},
        {"final_offset_b", {f.final_offset_b.x(), f.final_offset_b.y(), f.final_offset_b.z()}},
        {"drag_reduction_pct", f.drag_reduction_pct},
        {"optimum_b", {f.optimum.y_m / b, f.optimum.z_m / b}},
        {"optimum_reduction_pct", f.optimum.reduction_pct},
        {"final_error_b", m.final_error_b},
        {"overshoot_b", m.overshoot_b},
        {"max_step_b", m.max_step_b},
        {"total_variation_b", m.total_variation_b},
        {"fitness_j", f.fitness_j},
    };
  }
  const ClosestApproach& c = result.closest;
  j["closest_approach"] = {{"distance_m", std::isfinite(c.distance_m) ? nlohmann::json(c.distance_m) : nlohmann::json()},
                           {"tick", c.tick},
                           {"between", {c.first, c.second}}};
  std::ofstream out(dir / "summary.json");
  if (!out) throw std::runtime_error((dir / "summary.json").string() + ": cannot be written");
  out << j.dump(2) << "\n";
}

std::string summary_table(const config::Scenario& sc, const RunResult& result) {
  std::ostringstream o;
  char line[256];
  std::snprintf(line, sizeof line, "%-12s %-9s %9s %22s %17s %10s %10s\n", "follower", "converged", "t_conv[s]",
                "final (x,y,z) [b]", "optimum (y,z) [b]", "saved [%]", "best [%]");
  o << line;
  const double b = sc.span_m();
  for (const FollowerResult& f : result.followers) {
    std::snprintf(line, sizeof line, "%-12s %-9s %9.2f   (%5.2f, %5.3f, %5.3f)    (%6.3f, %5.3f) %10.1f %10.1f\n",
                  f.id.c_str(), f.metrics.converged ? "yes" : "no", f.metrics.t_converge_s, f.final_offset_b.x(),
                  f.final_offset_b.y(), f.final_offset_b.z(), f.optimum.y_m / b, f.optimum.z_m / b,
                  f.drag_reduction_pct, f.optimum.reduction_pct);
    o << line;
  }
  return o.str();
}

}  // namespace upwash::sim
