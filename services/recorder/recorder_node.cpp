#include "recorder_node.hpp"

#include <algorithm>
#include <atomic>
#include <functional>
#include <thread>
#include <utility>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <unistd.h>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "upwash/dds/dds.hpp"
#include "upwash/service/checks.hpp"
#include "upwash/service/names.hpp"
#include "upwash/service/runtime.hpp"
#include "upwash/sim/run_folder.hpp"
#include "upwash/sim/run_tally.hpp"

namespace upwash::recorder {
namespace {

using service::Invalid;

constexpr std::uint64_t kNoTick = std::numeric_limits<std::uint64_t>::max();

/// Ticks held while incomplete in lockstep: the depth of the per-tick topics. The clock's window
/// keeps every producer within a few ticks of our tick_done, far inside this.
constexpr std::uint64_t kLockstepRing = dds::kPerTickHistoryDepth;
/// Wall clock: nothing waits for us, so we may fall behind while writing; hold a second at 1 kHz.
constexpr std::uint64_t kWallRing = 1024;
/// Wall clock: a tick still incomplete when every aircraft has published a Pose this many ticks
/// later, plus twice recovery.max_age_s (a follower measures a reply up to that late, and its
/// ESC's command comes after), is written as it is (a tick without a sample never gets one).
constexpr std::uint64_t kWallStaleTicks = 32;
static_assert(kWallStaleTicks + 2 * config::kMaxAgeTicks + 2 < kWallRing);

/// The stale window of a wall-clock run, in ticks (kWallStaleTicks).
std::uint64_t wall_stale_ticks(const config::Scenario& sc) {
  return kWallStaleTicks + 2 * static_cast<std::uint64_t>(std::ceil(sc.recovery.max_age_s / sc.dt_s));
}

/// Runs one job at a time on its own thread: the summary so far, whose optimum search (some 30 ms
/// with 3 aircraft) would otherwise hold up the step and with it the clock.
class BackgroundJob {
 public:
  BackgroundJob() = default;
  ~BackgroundJob() {
    if (worker_.joinable()) worker_.join();
  }
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  /// Starts `job` unless the last one is still running (then this one is skipped: the next will
  /// be newer). Throws the RunFolderError the last job ended with.
  void start(std::function<void()> job) {
    if (running_) return;
    finish();
    running_ = true;
    worker_ = std::thread([this, job = std::move(job)] {
      try {
        job();
      } catch (const sim::RunFolderError& e) {
        error_ = e.what();
      }
      running_ = false;
    });
  }
  /// Waits for the job; throws the RunFolderError it ended with.
  void finish() {
    if (worker_.joinable()) worker_.join();
    if (!error_.empty()) throw sim::RunFolderError(std::exchange(error_, {}));
  }

 private:
  std::thread worker_;
  std::atomic<bool> running_{false};
  std::string error_;  ///< written by the worker, read after the join
};

/// follower_status.csv: one row per FollowerStatus (a follower's fail-safe mode change, docs/
/// PROTOCOL.md "Fail-safe") as it comes, handed to the OS with one write(2). Not per tick, so
/// outside the run folder's tick accounting: on a resume the rows of ticks the folder no longer
/// holds (>= its resume tick) are cut, and come again from the followers' TRANSIENT_LOCAL history.
class StatusLog {
 public:
  StatusLog(const std::filesystem::path& dir, bool resume, std::uint64_t resume_tick)
      : path_(dir / "follower_status.csv") {
    std::string keep = kHeader;
    if (resume) {
      std::ifstream in(path_);
      std::string line;
      std::getline(in, line);  // the header
      while (std::getline(in, line) && !in.eof()) {  // a last line without its newline is torn
        const auto comma = line.find(',');
        if (comma == std::string::npos) break;
        try {
          if (std::stoull(line.substr(0, comma)) >= resume_tick) break;
        } catch (const std::exception&) {
          break;
        }
        keep += line + "\n";
      }
    }
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) throw sim::RunFolderError(path_.string() + ": cannot be written: " + std::strerror(errno));
    write_all(keep);
    resume_tick_ = resume ? resume_tick : 0;
  }
  ~StatusLog() {
    if (fd_ >= 0) {
      ::fsync(fd_);
      ::close(fd_);
    }
  }
  StatusLog(const StatusLog&) = delete;
  StatusLog& operator=(const StatusLog&) = delete;

  /// Appends a row, unless it was kept from before a restart.
  void append(const dds::FollowerStatus& s) {
    if (s.tick < resume_tick_) return;
    static constexpr const char* kModes[] = {"normal", "hold", "stand-off", "rejoin"};
    const char* mode = s.mode >= 0 && s.mode < 4 ? kModes[s.mode] : "unknown";
    char row[256];
    std::snprintf(row, sizeof row, "%llu,%.17g,%s,%s,%.17g,%.17g\n", static_cast<unsigned long long>(s.tick), s.t_s,
                  s.follower_id.c_str(), mode, s.command_y_m, s.command_z_m);
    write_all(row);
  }

 private:
  static constexpr const char* kHeader = "tick,t,follower_id,mode,command_y,command_z\n";
  void write_all(const std::string& text) {
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw sim::RunFolderError(path_.string() + ": write failed: " + std::strerror(errno));
      done += static_cast<std::size_t>(n);
    }
  }
  std::filesystem::path path_;
  int fd_ = -1;
  std::uint64_t resume_tick_ = 0;
};

/// What one follower produced for one tick: its sample and reply, and its ESC's command (for the
/// next tick) and state.
struct FollowerTick {
  bool has_sample = false, has_reply = false, has_command = false, has_state = false;
  dds::DragSample sample;
  dds::DragReply reply;
  dds::EscCommand command;
  dds::EscState state;
  [[nodiscard]] bool complete() const noexcept { return has_sample && has_reply && has_command && has_state; }
};

/// Takes every topic, holds incomplete ticks in a ring, and writes each tick, in tick order and
/// in member order, as soon as it is complete (so the files list rows in the in-process order).
class RecorderNode {
 public:
  /// Records into `writer`'s folder `dir`, from tick `recovered.ticks` on (0: a fresh run).
  RecorderNode(const service::ServiceContext& ctx, const std::filesystem::path& dir, sim::RunFolderWriter& writer,
               const sim::RecoveredRun& recovered)
      : sc_(ctx.scenario),
        dir_(dir),
        ticks_total_(sc_.ticks()),
        wall_(sc_.clock == config::ClockMode::Wall),
        stale_ticks_(wall_stale_ticks(sc_)),
        index_(sc_),
        writer_(writer),
        tally_(sc_, {}),
        rt_(ctx, std::string(service::kRecorderName)),
        infos_(rt_.participant()),
        poses_(rt_.participant(), dds::EndpointOptions{std::string(service::kAllAircraftPartitions)}),
        samples_(rt_.participant(), dds::EndpointOptions{std::string(service::kAllFollowerPartitions)}),
        commands_(rt_.participant(), dds::EndpointOptions{std::string(service::kAllFollowerPartitions)}),
        states_(rt_.participant()),
        replies_(rt_.participant(), dds::EndpointOptions{std::string(dds::kAllReplyPartitions)}),
        statuses_(rt_.participant(), dds::EndpointOptions{std::string(service::kAllFollowerPartitions)}),
        infos_held_(index_.size()),
        ring_(wall_ ? kWallRing : kLockstepRing),
        pose_slots_(ring_ * index_.size()),
        pose_held_(ring_ * index_.size(), false),
        pose_newest_(index_.size(), kNoTick),
        follower_slots_(ring_ * index_.followers()) {
    const int aircraft = static_cast<int>(index_.size()), followers = static_cast<int>(index_.followers());
    rt_.require_matched(infos_, aircraft);
    rt_.require_matched(poses_, aircraft);
    rt_.require_matched(samples_, followers);
    rt_.require_matched(commands_, followers);
    rt_.require_matched(states_, followers);
    rt_.require_matched(replies_, followers);
    // Woken by AircraftInfo and EscState only: EscState is the last sample of a follower's tick
    // (reply -> sample -> ESC -> state), so one wake per follower and tick takes every reader
    // instead of one wake per sample (11 a tick with 3 aircraft). A straggler is taken with the
    // next EscState, or by the housekeeping wake (25 ms) at the latest.
    rt_.step_on(infos_);
    rt_.step_on(states_);
    rt_.progress().describe_wait([this] { return missing(emitted_); });
    for (std::size_t m = 0; m < index_.size(); ++m) pose_records_.push_back({0, 0.0, index_.id(m), {}, 0.0});
    for (std::size_t i = 0; i < index_.followers(); ++i) {
      sample_records_.push_back({0, 0.0, index_.follower_id(i), {}, 0.0, 0.0, 0.0});
      command_records_.push_back({0, index_.follower_id(i), {}});
      state_records_.push_back({0, index_.follower_id(i), {}});
    }
    resume_from(recovered);
    status_log_.emplace(dir_, ctx.resume, resumed_from_);
  }

  /// Records until the run stops, then completes the run folder; returns the exit code
  /// (service::kExitFatal when the folder cannot be written: a full disk).
  int run() {
    try {
      if (rt_.announce_ready()) {
        if (resumed_from_ > 0) rt_.progress().publish(resumed_from_);  // announce_ready() said 0
        rt_.run([this] {
          // The step runs on a vendor thread: a write error ends the run here, not there.
          try {
            take_all();
            emit_complete();
            return true;
          } catch (const sim::RunFolderError& e) {
            fatal_ = e.what();
            return false;
          }
        });
        if (fatal_.empty()) take_all();  // whatever came with the stop
      }
      if (fatal_.empty()) {
        emit_rest();
        finish_folder();
      }
    } catch (const sim::RunFolderError& e) {
      fatal_ = e.what();
    }
    const int code = rt_.exit_code();
    if (fatal_.empty()) return code;
    std::fprintf(stderr, "%s: %s; stopping: the run folder holds %llu whole ticks\n", rt_.who().c_str(), fatal_.c_str(),
                 static_cast<unsigned long long>(written_));
    return service::kExitFatal;
  }

 private:
  // ---- taking -----------------------------------------------------------------------------

  void take_all() {
    statuses_.take_each([this](const dds::FollowerStatus& s) {
      const auto detail = [&] { return s.follower_id + " tick " + std::to_string(s.tick); };
      if (index_.find_follower(s.follower_id) < 0)
        return rt_.invalid().drop(Invalid::unknown_id, dds::Topic::FollowerStatus, detail);
      if (!service::finite(s)) return rt_.invalid().drop(Invalid::non_finite, dds::Topic::FollowerStatus, detail);
      status_log_->append(s);
    });
    info_in_.clear();
    infos_.take(info_in_);
    for (const dds::AircraftInfo& a : info_in_) on_info(a);
    pose_in_.clear();
    poses_.take(pose_in_);
    for (const dds::Pose& p : pose_in_) on_pose(p);
    sample_in_.clear();
    samples_.take(sample_in_);
    for (const dds::DragSample& s : sample_in_) on_follower_data(s, s.follower_id, s.tick, dds::Topic::DragSample);
    command_in_.clear();
    commands_.take(command_in_);
    for (const dds::EscCommand& c : command_in_) on_follower_data(c, c.follower_id, c.tick, dds::Topic::EscCommand);
    state_in_.clear();
    states_.take(state_in_);
    for (const dds::EscState& s : state_in_) on_follower_data(s, s.follower_id, s.tick, dds::Topic::EscState);
    reply_in_.clear();
    replies_.take(reply_in_);
    for (const dds::DragReply& r : reply_in_) on_follower_data(r, r.follower_id, r.tick, dds::Topic::DragReply);
  }

  void on_info(const dds::AircraftInfo& a) {
    const int m = index_.find(a.id);
    if (m < 0) return rt_.invalid().drop(Invalid::unknown_id, dds::Topic::AircraftInfo, [&] { return a.id; });
    if (!service::finite(a))
      return rt_.invalid().drop(Invalid::non_finite, dds::Topic::AircraftInfo, [&] { return a.id; });
    infos_held_[static_cast<std::size_t>(m)] = a;
  }

  /// Checks `tick` against the ring; true when a sample for it can be held. In wall-clock runs,
  /// data far ahead first pushes the stale ticks out.
  bool accept_tick(std::uint64_t tick, dds::Topic topic, const std::string& id, bool quiet_if_past = false) {
    const auto detail = [&] { return id + " tick " + std::to_string(tick); };
    if (tick >= ticks_total_) {
      rt_.invalid().drop(Invalid::future_tick, topic, detail);
      return false;
    }
    if (tick < resumed_from_) return false;  // recorded before a restart: the writers' history, expected
    if (wall_)
      while (tick >= emitted_ + ring_) emit_tick(emitted_);  // we fell a whole ring behind
    if (tick < emitted_) {
      // Wall clock: a tick written out as stale; its data came, but too late.
      if (!quiet_if_past) rt_.invalid().drop(wall_ ? Invalid::late : Invalid::past_tick, topic, detail);
      return false;
    }
    if (tick >= emitted_ + ring_) {
      rt_.invalid().drop(Invalid::future_tick, topic, detail);
      return false;
    }
    held_until_ = std::max(held_until_, tick + 1);
    return true;
  }

  void on_pose(const dds::Pose& p) {
    const int m = index_.find(p.id);
    const auto detail = [&] { return p.id + " tick " + std::to_string(p.tick); };
    if (m < 0) return rt_.invalid().drop(Invalid::unknown_id, dds::Topic::Pose, detail);
    if (!service::finite(p)) return rt_.invalid().drop(Invalid::non_finite, dds::Topic::Pose, detail);
    if (!accept_tick(p.tick, dds::Topic::Pose, p.id)) return;
    const std::size_t at = (p.tick % ring_) * index_.size() + static_cast<std::size_t>(m);
    if (pose_newest_[static_cast<std::size_t>(m)] == kNoTick || p.tick > pose_newest_[static_cast<std::size_t>(m)])
      pose_newest_[static_cast<std::size_t>(m)] = p.tick;
    if (pose_held_[at]) return rt_.invalid().drop(Invalid::past_tick, dds::Topic::Pose, detail);  // a second Pose(k)
    pose_slots_[at] = p;
    pose_held_[at] = true;
  }

  /// A follower's sample, reply, command or state. An EscCommand is for the tick after the one
  /// whose sample produced it, so it is held with that one.
  template <class Msg>
  void on_follower_data(const Msg& msg, const std::string& id, std::uint64_t tick, dds::Topic topic) {
    const int f = index_.find_follower(id);
    const auto detail = [&] { return id + " tick " + std::to_string(tick); };
    if (f < 0) return rt_.invalid().drop(Invalid::unknown_id, topic, detail);
    if (!service::finite(msg)) return rt_.invalid().drop(Invalid::non_finite, topic, detail);
    const bool is_command = topic == dds::Topic::EscCommand;
    if (is_command && tick == 0)
      return rt_.invalid().drop(Invalid::past_tick, topic, detail);  // commands start at tick 1
    const std::uint64_t slot_tick = is_command ? tick - 1 : tick;
    // A follower resends a request whose reply is slow, and each copy is answered: keep the first.
    const bool is_reply = topic == dds::Topic::DragReply;
    if (!accept_tick(slot_tick, topic, id, is_reply)) return;
    FollowerTick& ft = follower_slots_[(slot_tick % ring_) * index_.followers() + static_cast<std::size_t>(f)];
    bool* held = nullptr;
    if constexpr (std::is_same_v<Msg, dds::DragSample>) held = &ft.has_sample;
    if constexpr (std::is_same_v<Msg, dds::DragReply>) held = &ft.has_reply;
    if constexpr (std::is_same_v<Msg, dds::EscCommand>) held = &ft.has_command;
    if constexpr (std::is_same_v<Msg, dds::EscState>) held = &ft.has_state;
    if (*held) {
      if (!is_reply) rt_.invalid().drop(Invalid::past_tick, topic, detail);  // a second sample for this tick
      return;
    }
    *held = true;
    if constexpr (std::is_same_v<Msg, dds::DragSample>) ft.sample = msg;
    if constexpr (std::is_same_v<Msg, dds::DragReply>) ft.reply = msg;
    if constexpr (std::is_same_v<Msg, dds::EscCommand>) ft.command = msg;
    if constexpr (std::is_same_v<Msg, dds::EscState>) ft.state = msg;
  }

  // ---- writing ------------------------------------------------------------------------------

  /// Complete = every aircraft's Pose and every follower's sample, reply, command and state (and
  /// every AircraftInfo, once). In wall-clock runs the ticks that never complete (a late reply:
  /// no sample) are pushed out as stale by accept_tick() and at the end.
  bool complete(std::uint64_t tick) const {
    if (tick >= ticks_total_ || !every_info_held()) return false;
    const std::size_t at = (tick % ring_) * index_.size();
    for (std::size_t m = 0; m < index_.size(); ++m)
      if (!pose_held_[at + m]) return false;
    for (std::size_t i = 0; i < index_.followers(); ++i) {
      const FollowerTick& ft = follower_slots_[(tick % ring_) * index_.followers() + i];
      if (!ft.complete()) return false;
    }
    return true;
  }

  /// What tick `tick` still lacks, in words (the first thing), for a stalled run's report.
  std::string missing(std::uint64_t tick) const {
    if (tick >= ticks_total_) return "";
    for (std::size_t m = 0; m < index_.size(); ++m)
      if (!infos_held_[m]) return "AircraftInfo(" + index_.id(m) + ")";
    const std::string at = ", tick " + std::to_string(tick) + ")";
    for (std::size_t m = 0; m < index_.size(); ++m)
      if (!pose_held_[(tick % ring_) * index_.size() + m]) return "Pose(" + index_.id(m) + at;
    for (std::size_t i = 0; i < index_.followers(); ++i) {
      const FollowerTick& ft = follower_slots_[(tick % ring_) * index_.followers() + i];
      const std::string& id = index_.follower_id(i);
      if (!ft.has_reply) return "DragReply(" + id + at;
      if (!ft.has_sample) return "DragSample(" + id + at;
      if (!ft.has_state) return "EscState(" + id + at;
      if (!ft.has_command) return "EscCommand(" + id + ", tick " + std::to_string(tick + 1) + ")";
    }
    return "";
  }

  bool every_info_held() const {
    return std::all_of(infos_held_.begin(), infos_held_.end(), [](const auto& info) { return info.has_value(); });
  }

  /// Wall clock: every aircraft has gone stale_ticks_ past `tick`, so what is missing is lost.
  bool stale(std::uint64_t tick) const {
    for (std::uint64_t newest : pose_newest_)
      if (newest == kNoTick || newest < tick + stale_ticks_) return false;
    return true;
  }

  /// Writes every tick that is complete (wall clock: or stale), hands the rows to the operating
  /// system, and only then counts them done in the Progress that gates the clock. Once per
  /// simulated second also fsyncs the CSVs and replaces summary.json with the results so far.
  void emit_complete() {
    if (!aircraft_written_ && every_info_held()) write_aircraft();
    while (emitted_ < held_until_ && (complete(emitted_) || (wall_ && stale(emitted_)))) emit_tick(emitted_);
    hand_out();
    if (written_ >= next_sync_) {
      writer_.sync();
      summary_so_far_.start([this, so_far = tally_, ticks = written_, members = members()]() mutable {
        write_summary(so_far.finish(ticks), members);
      });
      next_sync_ = (written_ / ticks_per_sync_ + 1) * ticks_per_sync_;
    }
    if (written_ != rt_.progress().tick_done()) rt_.progress().advance(written_, service::SteadyClock::now());
  }

  /// Hands every emitted row to the operating system.
  void hand_out() {
    writer_.write_out();
    written_ = emitted_;
  }

  /// At the end: every tick still held, complete or not (an interrupted or wall-clock run).
  void emit_rest() {
    while (emitted_ < held_until_) emit_tick(emitted_);
    hand_out();
  }

  void emit_tick(std::uint64_t k) {
    const double t = static_cast<double>(k) * sc_.dt_s;  // as run_scenario computes it
    const std::size_t at = (k % ring_) * index_.size();
    std::size_t poses_held = 0;
    for (std::size_t m = 0; m < index_.size(); ++m) {
      if (!pose_held_[at + m]) continue;
      ++poses_held;
      const dds::Pose& p = pose_slots_[at + m];
      tick_poses_[m] = {{p.x_m, p.y_m, p.z_m}, p.yaw_rad};
      sim::PoseRecord& r = pose_records_[m];
      r.tick = k;
      r.t_s = t;
      r.position_m = {p.x_m, p.y_m, p.z_m};
      r.yaw_rad = p.yaw_rad;
      writer_.on_pose(r);
      pose_held_[at + m] = false;
    }
    if (poses_held == index_.size()) tally_.add_poses(k, tick_poses_);  // the closest approach, the final formation
    for (std::size_t i = 0; i < index_.followers(); ++i) {
      FollowerTick& ft = follower_slots_[(k % ring_) * index_.followers() + i];
      if (ft.has_sample) {
        sim::SampleRecord& r = sample_records_[i];
        r.tick = k;
        r.t_s = t;
        r.relative_m = {ft.sample.rel_x_m, ft.sample.rel_y_m, ft.sample.rel_z_m};
        r.cost = ft.sample.cost;
        r.delta_cd_true = ft.sample.delta_cd_true;
        r.delta_cl = ft.sample.delta_cl;
        writer_.on_sample(r);
      }
      if (ft.has_command) {
        sim::CommandRecord& r = command_records_[i];
        r.tick = k + 1;
        r.command_m = {ft.command.rel_y_m, ft.command.rel_z_m};
        writer_.on_command(r);
      }
      if (ft.has_state) {
        sim::EscStateRecord& r = state_records_[i];
        r.tick = k;
        r.estimate.centre_m = {ft.state.centre_y_m, ft.state.centre_z_m};
        for (int j = 0; j < 4; ++j) {
          r.estimate.state[j] = ft.state.state[static_cast<std::size_t>(j)];
          r.estimate.covariance[j] = ft.state.covariance[static_cast<std::size_t>(j)];
        }
        writer_.on_esc_state(r);
      }
      if (ft.has_reply) {
        const dds::DragReply& r = ft.reply;
        writer_.on_reply({k, r.follower_id, r.request_id, r.delta_cl, r.delta_cd, r.status, r.shard});
      }
      if (ft.has_sample && ft.has_command && ft.has_state)
        tally_.add(i, k, sample_records_[i].relative_m, sample_records_[i].delta_cd_true, command_records_[i].command_m,
                   state_records_[i].estimate.covariance);
      ft.has_sample = ft.has_reply = ft.has_command = ft.has_state = false;
    }
    emitted_ = k + 1;
  }

  /// Takes up where a killed recorder left the folder: the tally replayed from the rows of the
  /// ticks it holds whole (sim::replay_run feeds it as emit_tick() does), every counter at that tick.
  void resume_from(const sim::RecoveredRun& run) {
    sim::replay_run(run, sc_, tally_);
    emitted_ = written_ = held_until_ = resumed_from_ = run.ticks;
    next_sync_ = (run.ticks / ticks_per_sync_ + 1) * ticks_per_sync_;
  }

  void finish_folder() {
    if (emitted_ < ticks_total_)
      std::fprintf(stderr, "%s: recorded %llu of %llu ticks\n", rt_.who().c_str(),
                   static_cast<unsigned long long>(emitted_), static_cast<unsigned long long>(ticks_total_));
    writer_.close();
    summary_so_far_.finish();
    if (!aircraft_written_) write_aircraft();  // with the aircraft that announced themselves
    // The launcher adds what it knows of the processes (docs/PROTOCOL.md step 8).
    write_summary(tally_.finish(ticks_total_), members());
  }

  /// aircraft.csv, from every AircraftInfo held (all of them once the first tick is complete).
  void write_aircraft() {
    std::vector<sim::AircraftRecord> aircraft;
    for (const auto& info : infos_held_)
      if (info)
        aircraft.push_back({info->id,
                            info->role == dds::AircraftRole::leader,
                            info->leader_id,
                            {.speed_mps = info->speed_mps,
                             .alpha_rad = info->alpha_rad,
                             .lift_coefficient = info->lift_coefficient,
                             .span_m = info->span_m,
                             .area_m2 = info->area_m2,
                             .oswald = info->oswald}});
    sim::write_aircraft(dir_, aircraft);
    aircraft_written_ = true;
  }

  /// The run's processes as their participants announce them (docs/PROTOCOL.md, "Identity"):
  /// this one and every member seen, with pid and build; their exits are the launcher's to add.
  std::vector<sim::ProcessRecord> members() const {
    const auto record = [](const std::string& name, const service::Identity& id) {
      return sim::ProcessRecord{name, static_cast<long>(id.pid), std::nullopt, id.vendor, id.vendor_version,
                                id.git_revision};
    };
    std::vector<sim::ProcessRecord> out{record(rt_.name(), rt_.identity())};
    for (const auto& [name, id] : rt_.run_members()) out.push_back(record(name, id));
    return out;
  }

  /// summary.json with the results so far and the processes seen.
  void write_summary(const sim::RunResult& result, const std::vector<sim::ProcessRecord>& processes) {
    sim::write_summary(dir_, std::string(dds::vendor_name()), processes, sc_, result);
  }

  const config::Scenario& sc_;
  std::filesystem::path dir_;
  std::uint64_t ticks_total_;
  bool wall_;
  std::uint64_t stale_ticks_;  ///< wall clock: wall_stale_ticks
  service::AircraftIndex index_;
  sim::RunFolderWriter& writer_;
  sim::RunTally tally_;
  std::vector<aero::AircraftPose> tick_poses_ = std::vector<aero::AircraftPose>(sc_.members());
  service::ServiceRuntime rt_;
  dds::Reader<dds::AircraftInfo> infos_;
  dds::Reader<dds::Pose> poses_;
  dds::Reader<dds::DragSample> samples_;
  dds::Reader<dds::EscCommand> commands_;
  dds::Reader<dds::EscState> states_;
  dds::Reader<dds::DragReply> replies_;
  dds::Reader<dds::FollowerStatus> statuses_;

  std::vector<std::optional<dds::AircraftInfo>> infos_held_;
  std::uint64_t ring_;                 ///< ticks held
  std::vector<dds::Pose> pose_slots_;  ///< ring_ ticks x aircraft
  std::vector<bool> pose_held_;
  std::vector<std::uint64_t> pose_newest_;    ///< per aircraft, the newest tick of its Pose held
  std::vector<FollowerTick> follower_slots_;  ///< ring_ ticks x followers
  std::uint64_t emitted_ = 0;                 ///< ticks given to the writer so far
  std::uint64_t written_ = 0;                 ///< ticks handed to the operating system: our tick_done
  /// fsync and summary.json once per simulated second (1/dt ticks), at the first tick count past next_sync_.
  std::uint64_t ticks_per_sync_ = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(1.0 / sc_.dt_s)));
  std::uint64_t next_sync_ = ticks_per_sync_;
  bool aircraft_written_ = false;
  std::uint64_t resumed_from_ = 0;  ///< the first tick this process records (> 0 after a restart)
  std::optional<StatusLog> status_log_;
  BackgroundJob summary_so_far_;    ///< summary.json once per simulated second
  std::string fatal_;               ///< why the run folder can no longer be written (a full disk); empty: it can
  std::uint64_t held_until_ = 0;    ///< 1 + the newest tick any sample was held for

  std::vector<sim::PoseRecord> pose_records_;  ///< reused rows, ids set once
  std::vector<sim::SampleRecord> sample_records_;
  std::vector<sim::CommandRecord> command_records_;
  std::vector<sim::EscStateRecord> state_records_;

  std::vector<dds::AircraftInfo> info_in_;
  std::vector<dds::Pose> pose_in_;
  std::vector<dds::DragSample> sample_in_;
  std::vector<dds::EscCommand> command_in_;
  std::vector<dds::EscState> state_in_;
  std::vector<dds::DragReply> reply_in_;
};

}  // namespace

int run_recorder(const service::ServiceContext& ctx, const std::filesystem::path& out_dir) {
  std::unique_ptr<sim::RunFolderWriter> writer;
  sim::RecoveredRun recovered;
  try {
    if (ctx.resume) {
      recovered = sim::recover_run_folder(out_dir, ctx.scenario);
      std::fprintf(stderr, "%s: resuming %s at tick %llu\n", ctx.program.c_str(), out_dir.c_str(),
                   static_cast<unsigned long long>(recovered.ticks));
    }
    writer = std::make_unique<sim::RunFolderWriter>(out_dir, ctx.scenario, sim::RunKind::Distributed,
                                                    sim::WriterOptions{.append = ctx.resume, .calls = {}});
  } catch (const sim::RunFolderError& e) {
    std::fprintf(stderr, "%s: %s\n", ctx.program.c_str(), e.what());
    return service::kExitFatal;
  } catch (const std::runtime_error& e) {
    throw service::UsageError(std::string("--out: ") + e.what());
  }
  return RecorderNode(ctx, out_dir, *writer, recovered).run();
}

}  // namespace upwash::recorder
