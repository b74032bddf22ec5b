// A run folder on disk: scenario.yaml, one CSV per topic, aircraft.csv, summary.json (DESIGN.md section 8).
// Both the in-process run (upwash-lab sim) and the DDS recorder write it, so they compare file to file.
#pragma once

#include "upwash/config/scenario.hpp"
#include "upwash/sim/records.hpp"
#include "upwash/sim/run_tally.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace upwash::sim {

/// A process that took part in a run.
struct ProcessRecord {
  std::string name;
  long pid = 0;
  int exit_code = 0;
};

/// Which run writes the folder: a distributed run also keeps the drag replies.
enum class RunKind { InProcess, Distributed };

/// Writes a run's records as CSV (17 significant digits, so files compare to 1e-9 m).
class RunFolderWriter final : public RunObserver {
 public:
  /// Creates `dir` (and parents) and opens the CSVs (a distributed run's also drag_replies.csv).
  /// Throws std::runtime_error naming the path.
  RunFolderWriter(const std::filesystem::path& dir, const config::Scenario& scenario,
                  RunKind kind = RunKind::InProcess);
  ~RunFolderWriter() override;
  RunFolderWriter(const RunFolderWriter&) = delete;
  RunFolderWriter& operator=(const RunFolderWriter&) = delete;

  void on_pose(const PoseRecord& r) override;
  void on_sample(const SampleRecord& r) override;
  void on_command(const CommandRecord& r) override;
  void on_esc_state(const EscStateRecord& r) override;
  /// A row of drag_replies.csv; only for RunKind::Distributed (throws std::logic_error otherwise).
  void on_reply(const ReplyRecord& r);
  /// Flush and close the CSVs.
  void close();

 private:
  struct File;
  std::unique_ptr<File> poses_, samples_, commands_, states_, replies_;
};

/// Writes aircraft.csv: the aircraft of a distributed run, one row each, in the order given.
void write_aircraft(const std::filesystem::path& dir, const std::vector<AircraftRecord>& aircraft);

/// Writes summary.json: vendor, processes and per-follower results (converged, t_converge_s,
/// final_offset_b, drag_reduction_pct, plus the optimum and the other convergence figures).
void write_summary(const std::filesystem::path& dir, const std::string& vendor,
                   const std::vector<ProcessRecord>& processes, const config::Scenario& scenario,
                   const RunResult& result);

/// The summary as a printable table (one row per follower).
std::string summary_table(const config::Scenario& scenario, const RunResult& result);

}  // namespace upwash::sim
