// A run folder on disk: scenario.yaml, one CSV per topic, aircraft.csv, summary.json (DESIGN.md section 8).
// Both the in-process run (upwash-lab sim) and the DDS recorder write it, so they compare file to file.
// Rows go to the operating system with write(2) when the writer is told (write_out(), the recorder
// once per step), whole rows only; the small files are replaced atomically (write, fsync, rename).
// A recorder that was killed reopens its folder with recover_run_folder() (docs/PROTOCOL.md step 7).
#pragma once

#include "upwash/config/scenario.hpp"
#include "upwash/sim/records.hpp"
#include "upwash/sim/run_tally.hpp"

#include <sys/types.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace upwash::sim {

/// A process that took part in a run.
struct ProcessRecord {
  std::string name;
  long pid = 0;
  std::optional<int> exit_code;  ///< none: not known to the writer (the recorder; the launcher knows)
  std::string vendor{};          ///< its DDS vendor and version, "" for none
  std::string vendor_version{};
  std::string git_revision{};  ///< the commit it was built from
};

/// Which run writes the folder: a distributed run also keeps the drag replies.
enum class RunKind { InProcess, Distributed };

/// A write, fsync or rename of the run folder failed (a full disk, an I/O error). The message
/// names the file and the error; the file holds whole rows only (a partly written tick is cut off).
class RunFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The system calls the writer makes on its files: the seam through which a test injects a failing
/// write or fsync (a full disk without a full disk).
struct FileCalls {
  ssize_t (*write)(int fd, const void* data, std::size_t bytes) = ::write;
  int (*fsync)(int fd) = ::fsync;
};

/// How a RunFolderWriter opens its CSVs.
struct WriterOptions {
  /// Append to the CSVs as recover_run_folder() left them (a resume); false: create them afresh.
  bool append = false;
  FileCalls calls;
};

/// Writes a run's records as CSV (17 significant digits: every double parses back to itself).
class RunFolderWriter final : public RunObserver {
 public:
  /// Creates `dir` (and parents), writes scenario.yaml and opens the CSVs (a distributed run's also
  /// drag_replies.csv). Throws std::runtime_error naming the path when a file cannot be opened,
  /// RunFolderError when a write fails.
  RunFolderWriter(const std::filesystem::path& dir, const config::Scenario& scenario, RunKind kind = RunKind::InProcess,
                  const WriterOptions& options = {});
  /// Closes the files; rows not yet handed out by write_out() or close() are dropped.
  ~RunFolderWriter() override;
  RunFolderWriter(const RunFolderWriter&) = delete;
  RunFolderWriter& operator=(const RunFolderWriter&) = delete;

  void on_pose(const PoseRecord& r) override;
  void on_sample(const SampleRecord& r) override;
  void on_command(const CommandRecord& r) override;
  void on_esc_state(const EscStateRecord& r) override;
  /// A row of drag_replies.csv; only for RunKind::Distributed (throws std::logic_error otherwise).
  void on_reply(const ReplyRecord& r);
  /// Hands every row given so far to the operating system, one write(2) per file; also done by
  /// itself when a file's rows reach 64 KiB. Throws RunFolderError (the file then ends at its
  /// last whole row written before, and the writer refuses every later row).
  void write_out();
  /// write_out(), then fsync every CSV. Throws RunFolderError.
  void sync();
  /// sync(), then close the CSVs. Throws RunFolderError.
  void close();

 private:
  struct File;
  std::unique_ptr<File> poses_, samples_, commands_, states_, replies_;
};

/// Replaces `file` with `text` atomically: writes FILE.tmp in the same folder, fsyncs it, renames
/// it over `file` and fsyncs the folder. Throws RunFolderError naming the file and the error.
void replace_file(const std::filesystem::path& file, const std::string& text, const FileCalls& calls = {});

/// Writes aircraft.csv (atomically): the aircraft of a distributed run, one row each, in the order given.
void write_aircraft(const std::filesystem::path& dir, const std::vector<AircraftRecord>& aircraft);

/// Writes summary.json (atomically): vendor, processes and per-follower results (converged,
/// t_converge_s, final_offset_b, drag_reduction_pct, plus the optimum and the other convergence figures).
void write_summary(const std::filesystem::path& dir, const std::string& vendor,
                   const std::vector<ProcessRecord>& processes, const config::Scenario& scenario,
                   const RunResult& result);

/// The summary as a printable table (one row per follower).
std::string summary_table(const config::Scenario& scenario, const RunResult& result);

/// What a distributed run's folder holds after recover_run_folder(): the rows of its first
/// `ticks` ticks, in file order (esc_commands.csv: the commands for ticks 1 .. `ticks`, issued at
/// ticks 0 .. `ticks` - 1).
struct RecoveredRun {
  std::uint64_t ticks = 0;
  std::vector<PoseRecord> poses;
  std::vector<SampleRecord> samples;
  std::vector<CommandRecord> commands;
  std::vector<EscStateRecord> states;
  std::vector<ReplyRecord> replies;
};

/// Reopens the folder a killed recorder of `scenario` left (RunKind::Distributed): parses every
/// per-tick CSV, cuts a torn last line (no newline, or a row that does not parse, is out of order
/// or names an unknown id) and everything after it, takes as complete the ticks D that every file
/// holds whole (lockstep: every member's or follower's row; wall clock, where a tick may lack rows,
/// up to the last tick of the file that ends first), cuts every file to its header and the rows of
/// ticks < D, and returns those rows. A missing folder or file counts as empty (D = 0). Throws RunFolderError when a
/// file cannot be read or truncated, or when the folder's scenario.yaml is another scenario's.
RecoveredRun recover_run_folder(const std::filesystem::path& dir, const config::Scenario& scenario);

/// Feeds `tally` the ticks 0 .. run.ticks - 1 of `run` as the recorder feeds it from the topics:
/// the poses of a tick with every aircraft's, each follower's tick with its sample, its command
/// (for the next tick) and its ESC state. The rows hold the very doubles written, so the tally is
/// the one the killed recorder had.
void replay_run(const RecoveredRun& run, const config::Scenario& scenario, RunTally& tally);

}  // namespace upwash::sim
