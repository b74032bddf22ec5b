// What every service process does besides its own job: join the domain, wait for its peers,
// say ready, repeat its Progress, follow RunControl, notice lost peers and signals.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "upwash/dds/participant.hpp"
#include "upwash/dds/reader.hpp"
#include "upwash/dds/waitset.hpp"
#include "upwash/dds/writer.hpp"
#include "upwash/service/cli.hpp"
#include "upwash/service/identity.hpp"
#include "upwash/service/invalid_data.hpp"
#include "upwash/service/progress.hpp"

namespace upwash::service {

/// Where a run is, from one process's point of view.
enum class RunState {
  running,      ///< go on
  stopped,      ///< RunControl stop received: the run is over, exit 0
  interrupted,  ///< SIGINT/SIGTERM: exit 0
  failed,       ///< a peer was lost after the start (already reported on stderr): exit 1
};

/// How often run()'s own thread takes RunControl, checks the clock's silence and runs the step.
/// RunControl is read here rather than by a step_on() reader so that the hot path never pays for it.
inline constexpr std::chrono::milliseconds kHousekeepingPeriod{25};
/// After the start, a participant that has published nothing for this long is lost: every process
/// repeats its Progress every 50 ms (kProgressRepeat), the clock its RunControl every
/// kRunControlRepeat. Checked by the application rather than by DDS liveliness, which Fast DDS 2.9
/// did not report for a killed process here (measured: alive_count stayed up for 8 s past a 1 s
/// lease), so that both vendors behave the same.
inline constexpr std::chrono::milliseconds kPeerSilence{1000};
/// How often the clock repeats RunControl{start} while the run goes on, so that every process can
/// tell that the clock is still there.
inline constexpr std::chrono::milliseconds kRunControlRepeat{250};
/// A node whose Progress has not moved for this long repeats its recent outputs (repeat_while_waiting).
inline constexpr std::chrono::milliseconds kRepeatWhileWaiting{200};
/// How often a process looks at the identities its peers announce (Identity; start-up and
/// housekeeping only).
inline constexpr std::chrono::milliseconds kIdentityCheck{500};

/// DDS QoS choices of a run; every process of the run derives the same from the scenario.
dds::QosOptions qos_options(const config::Scenario& scenario);

/// The common machinery of one service process, participant named `name` ("uav/leader", ...).
/// A node creates its writers and readers on participant(), names with step_on() the readers
/// whose data should make it compute, states what must be matched before the run may start,
/// calls announce_ready(), then run(step, deadline) with `step` = "take everything; compute",
/// and returns exit_code().
///
/// Threads: `step` runs on the DDS vendor's thread that delivered the data (saving a thread
/// switch per sample, which is most of a lockstep tick's cost on 2 cores), or on the thread that
/// called run() when the deadline passed; never on two threads at once. Everything the node
/// touches in `step` is therefore only touched under the runtime's step lock.
class ServiceRuntime {
 public:
  /// Joins the context's domain as `name` and creates the Progress writer and RunControl reader.
  ServiceRuntime(const ServiceContext& context, std::string name);
  ~ServiceRuntime();
  ServiceRuntime(const ServiceRuntime&) = delete;
  ServiceRuntime& operator=(const ServiceRuntime&) = delete;

  /// The scenario and flags.
  [[nodiscard]] const ServiceContext& context() const noexcept { return context_; }
  [[nodiscard]] const config::Scenario& scenario() const noexcept { return context_.scenario; }
  /// The participant name, e.g. "wake/0".
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  /// "PROGRAM NAME", the start of every line this process logs.
  [[nodiscard]] const std::string& who() const noexcept { return who_; }
  /// The DDS participant to create endpoints on.
  [[nodiscard]] dds::Participant& participant() noexcept { return participant_; }
  /// After run() begins, data arriving on `reader` runs the step. Readers not named here are
  /// taken by the step whenever it runs for another reason.
  void step_on(dds::ReaderBase& reader) { step_readers_.push_back(&reader); }
  /// Counter of dropped samples; reported by exit_code().
  [[nodiscard]] InvalidData& invalid() noexcept { return invalid_; }
  /// This participant's Progress.
  [[nodiscard]] ProgressReporter& progress() noexcept { return progress_; }
  /// What this process announces of itself in its participant's user data.
  [[nodiscard]] const Identity& identity() const noexcept { return identity_; }
  /// Every participant of this run seen so far, by name (the latest identity each announced,
  /// whether it is still there or not; refused ones excluded). Updated every kIdentityCheck.
  [[nodiscard]] const std::map<std::string, Identity>& run_members() const noexcept { return members_; }

  /// While the run goes on and this participant's tick_done has not moved for kRepeatWhileWaiting,
  /// `repeat` is called (on run()'s thread, under the step lock), and again every
  /// kRepeatWhileWaiting: the node publishes its recent outputs again. A reader that lost them (it
  /// was restarted and its writer's history did not reach it: Fast DDS 2.9 fails to deliver
  /// TRANSIENT_LOCAL history to a late reader now and then, eProsima/Fast-DDS#3822) gets them
  /// then; the readers drop the repeats. Costs nothing while the run advances.
  void repeat_while_waiting(std::function<void()> repeat) { repeat_ = std::move(repeat); }

  /// Before ready, `writer` must have matched at least `readers` readers: a volatile sample written
  /// before its reader is matched on the writer's side is never delivered to that reader.
  void require_matched(const dds::WriterBase& writer, int readers);
  /// Before ready, `reader` must have matched at least `writers` writers.
  void require_matched(const dds::ReaderBase& reader, int writers);
  /// Wall clock: a peer was lost after the start (`what` says which): logged once, and the run
  /// goes on (the missing inputs are the fail-safe's business). The runtime calls it itself when
  /// the clock has been silent for kPeerSilence; the clock calls it for the other participants.
  /// (Lockstep pauses for a missing peer instead and fails after recovery.missing_timeout_s.)
  void peer_lost(const std::string& what);

  /// Waits until every require_matched() holds (logging what is missing every few seconds), then
  /// publishes Progress{name, tick_done} (0, or where a resumed node set it). False when
  /// interrupted first.
  bool announce_ready();
  /// What the node does when data arrives or its deadline passes: take everything, compute.
  /// Returns false when the node is done (the run then ends for it, state stopped).
  using Step = std::function<bool()>;
  /// When the node next wants its step to run without new data (max(): never).
  using Deadline = std::function<SteadyClock::time_point()>;
  /// Runs the step once, then whenever data arrives on a step_on() reader or `deadline()` passes,
  /// and does the housekeeping (RunControl, lost peers, Progress repeats, signals) in between,
  /// until the run is no longer running. Returns the final state. No step runs after it returns.
  RunState run(const Step& step, const Deadline& deadline = {});
  /// The run state (running until run() returns).
  [[nodiscard]] RunState state() const noexcept { return state_; }
  /// True once RunControl start was seen.
  [[nodiscard]] bool started() const noexcept { return started_; }
  /// Marks the run as failed with `reason` (one line on stderr); wait() then returns failed and
  /// exit_code() `code` (kExitFatal: a failure a restart cannot mend, e.g. a stalled run).
  void fail(const std::string& reason, int code = kExitFailure);
  /// Prints the dropped-sample counts and returns the exit code of the state (failed: the one
  /// fail() was given, else 0).
  int exit_code();

 private:
  struct Requirement {
    const dds::WriterBase* writer = nullptr;
    const dds::ReaderBase* reader = nullptr;
    int count = 0;
  };
  void housekeeping(SteadyClock::time_point now);
  /// Looks at the peers' identities (docs/PROTOCOL.md, "Identity"): records this run's members;
  /// the clock logs each peer it refuses; any other process fails (kExitFatal) when its run's
  /// clock runs another scenario or protocol and no clock agrees with it.
  void check_identities(SteadyClock::time_point now);
  std::string missing_matches() const;
  /// Runs the step now, or makes the thread running it run it again; never blocks.
  void request_step();
  [[nodiscard]] SteadyClock::time_point node_deadline() const {
    return deadline_ ? deadline_() : SteadyClock::time_point::max();
  }

  ServiceContext context_;
  std::string name_;
  std::string who_;
  Identity identity_;
  dds::Participant participant_;
  dds::WaitSet waitset_;
  ProgressReporter progress_;
  dds::Reader<dds::RunControl> run_control_;
  InvalidData invalid_;
  std::vector<Requirement> requirements_;
  std::vector<dds::ReaderBase*> step_readers_;
  Step step_;
  Deadline deadline_;
  std::mutex step_mutex_;  ///< held while the step or the housekeeping runs
  std::atomic<bool> step_requested_{false};
  SteadyClock::time_point planned_wake_{};  ///< when run()'s thread next looks (step lock)
  std::vector<dds::RunControl> run_control_samples_;
  RunState state_ = RunState::running;
  bool started_ = false;
  SteadyClock::time_point next_housekeeping_{};
  SteadyClock::time_point last_run_control_{};  ///< when RunControl was last heard
  bool peer_loss_noted_ = false;
  bool clock_missing_ = false;
  int failure_code_ = kExitFailure;
  SteadyClock::time_point next_identity_check_{};
  std::map<std::string, Identity> members_;
  std::set<std::pair<std::string, std::int64_t>> refused_;  ///< (name, pid) the clock has refused
  std::function<void()> repeat_;
  std::uint64_t repeat_seen_done_ = 0;        ///< tick_done when last looked
  SteadyClock::time_point repeat_due_{};      ///< when to repeat if it has not moved
};

}  // namespace upwash::service
