#include "clock_node.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "upwash/dds/dds.hpp"
#include "upwash/params/numbers.hpp"
#include "upwash/service/names.hpp"
#include "upwash/service/runtime.hpp"

namespace upwash::clock {
namespace {

using namespace std::chrono_literals;
using service::Invalid;
using service::RunState;
using service::SteadyClock;

/// The launcher parses our progress lines; more than two a second would only cost.
constexpr auto kProgressEvery = 500ms;
/// Wall clock: after the last tick, how long to wait for the stragglers before stopping anyway.
constexpr auto kWallEndGrace = 1s;
/// How long the stop may take to be acknowledged before we exit.
constexpr auto kStopAckTimeout = 2s;

class ClockNode {
 public:
  ClockNode(const service::ServiceContext& ctx, int shards, int window, std::FILE* out)
      : sc_(ctx.scenario),
        ticks_total_(sc_.ticks()),
        window_(static_cast<std::uint64_t>(window)),
        wall_(sc_.clock == config::ClockMode::Wall),
        out_(out),
        expected_(service::expected_participants(sc_, shards)),
        done_(expected_.size(), 0),
        seen_(expected_.size(), false),
        heard_at_(expected_.size()),
        lost_(expected_.size(), false),
        waiting_for_(expected_.size()),
        silent_since_(expected_.size()),
        missing_timeout_(seconds(sc_.recovery.missing_timeout_s)),
        stall_timeout_(seconds(sc_.recovery.stall_timeout_s)),
        rt_(ctx, std::string(service::kClockName)),
        tick_writer_(rt_.participant()),
        control_(rt_.participant()),
        progress_in_(rt_.participant()) {
    for (std::size_t i = 0; i < expected_.size(); ++i) by_name_.emplace(expected_[i].name, i);
    rt_.step_on(progress_in_);
    tick_.final_tick = ticks_total_ - 1;
    // The newest Tick again while the run waits: a restarted participant whose TRANSIENT_LOCAL
    // Tick did not arrive (Fast DDS, ServiceRuntime::repeat_while_waiting) would wait for ever.
    rt_.repeat_while_waiting([this] {
      if (next_tick_ > 0) publish_tick(next_tick_ - 1);
    });
  }

  /// Waits for everyone, runs the ticks, stops the run; returns the exit code.
  int run() {
    if (!rt_.announce_ready()) return rt_.exit_code();
    const RunState end = rt_.run([this] { return step(); }, [this] { return deadline(); });
    // The stop must reach everyone: they exit on it, and so do we, after this. Waited for here,
    // not in the step, which may run on the vendor thread that would take the acknowledgments.
    if (end == RunState::stopped) control_.wait_for_acknowledgments(kStopAckTimeout);
    return rt_.exit_code();
  }

 private:
  enum class Phase { waiting, running };

  static SteadyClock::duration seconds(double s) {
    return std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(s));
  }

  /// Takes the progress, starts the run when everyone is ready, releases ticks, stops at the
  /// end; false once stopped.
  bool step() {
    take_progress();
    const auto now = SteadyClock::now();
    // Readiness is exact: each process says ready once its writers have matched the readers it can
    // count, and a reader that matches later (a second wake shard's Pose reader) still gets the
    // samples it missed from the writer's history (per-tick topics are TRANSIENT_LOCAL: qos.cpp).
    if (phase_ == Phase::waiting && std::all_of(seen_.begin(), seen_.end(), [](bool s) { return s; })) start(now);
    if (phase_ == Phase::running) {
      if (!check_peers(now)) return true;  // the runtime has failed the run
      release(now);
      print_progress(now, false);
      if (finished(now)) {
        stop();
        return false;
      }
    }
    return true;
  }

  SteadyClock::time_point deadline() const {
    if (phase_ == Phase::running && wall_) {
      if (next_tick_ < ticks_total_) return tick_time(next_tick_);
      return tick_time(ticks_total_ - 1) + kWallEndGrace;
    }
    return SteadyClock::time_point::max();
  }

  SteadyClock::time_point tick_time(std::uint64_t k) const {
    return wall_start_ + std::chrono::duration_cast<SteadyClock::duration>(
                             std::chrono::duration<double>(static_cast<double>(k) * sc_.dt_s));
  }

  std::uint64_t barrier_done() const {
    std::uint64_t low = std::numeric_limits<std::uint64_t>::max();
    for (std::size_t i = 0; i < expected_.size(); ++i)
      if (expected_[i].barrier) low = std::min(low, done_[i]);
    return low;
  }

  void take_progress() {
    const auto now = SteadyClock::now();
    progress_in_.take_each([&](const dds::Progress& p) {
      const auto it = by_name_.find(p.participant);
      const auto detail = [&] { return p.participant + " tick_done " + std::to_string(p.tick_done); };
      if (it == by_name_.end()) {
        if (p.participant != rt_.name()) rt_.invalid().drop(Invalid::unknown_id, dds::Topic::Progress, detail);
        return;
      }
      const std::size_t i = it->second;
      heard_at_[i] = now;  // its repeats say it is there, whatever the value
      waiting_for_[i] = p.waiting_for;
      if (p.tick_done > ticks_total_) {
        rt_.invalid().drop(Invalid::future_tick, dds::Topic::Progress, detail);
      } else if (p.tick_done < done_[i]) {
        rt_.invalid().drop(Invalid::past_tick, dds::Topic::Progress, detail);
      } else {
        done_[i] = p.tick_done;
        seen_[i] = true;
      }
    });
  }

  void start(SteadyClock::time_point now) {
    control_.write({dds::run_command::start, ticks_total_ - 1});
    phase_ = Phase::running;
    wall_start_ = now;
    if (wall_ && rt_.context().resume) {
      // A restarted wall clock goes on from the furthest tick anyone has done (the ticks its
      // predecessor released), paced from now: simulated time stood still while it was away.
      // (A lockstep clock needs nothing: it releases from the barrier, service::expected_participants.)
      next_tick_ = std::min(ticks_total_, *std::max_element(done_.begin(), done_.end()));
      wall_start_ = now - (tick_time(next_tick_) - wall_start_);
      std::fprintf(stderr, "%s: resuming the wall clock at tick %llu\n", rt_.who().c_str(),
                   static_cast<unsigned long long>(next_tick_));
    }
    next_control_repeat_ = now + service::kRunControlRepeat;
    std::fill(heard_at_.begin(), heard_at_.end(), now);
    progress_at_ = now;
  }

  /// Repeats the start (everyone watches for it: service::kPeerSilence), notices participants
  /// whose Progress repeats stopped (missing) or came back, and a run that stopped advancing with
  /// everyone there (stalled); false when that failed the run.
  bool check_peers(SteadyClock::time_point now) {
    if (now >= next_control_repeat_) {
      control_.write({dds::run_command::start, ticks_total_ - 1});
      next_control_repeat_ = now + service::kRunControlRepeat;
    }
    for (std::size_t i = 0; i < expected_.size(); ++i) {
      const auto silent = now - heard_at_[i];
      const std::string& name = expected_[i].name;
      if (lost_[i] && silent <= service::kPeerSilence) {
        lost_[i] = false;
        std::fprintf(stderr, "%s: %s is back after %.2f s; the run goes on\n", rt_.who().c_str(), name.c_str(),
                     std::chrono::duration<double>(now - silent_since_[i]).count());
      } else if (!lost_[i] && silent > service::kPeerSilence) {
        lost_[i] = true;
        silent_since_[i] = heard_at_[i];
        if (wall_) {
          rt_.peer_lost(name + " has been silent for " + std::to_string(service::kPeerSilence.count()) +
                        " ms after the start (its process died or stopped answering)");
        } else {
          std::fprintf(stderr, "%s: %s is missing (silent for %lld ms: dead or frozen); no new tick until it is back, "
                       "at most %.1f s\n", rt_.who().c_str(), name.c_str(),
                       static_cast<long long>(service::kPeerSilence.count()), sc_.recovery.missing_timeout_s);
        }
      } else if (lost_[i] && !wall_ && silent > missing_timeout_) {
        rt_.fail(name + " has been missing for " + params::format_double(sc_.recovery.missing_timeout_s) +
                 " s (recovery.missing_timeout_s): its process died or hangs and did not come back; giving up",
                 service::kExitFatal);
      }
    }
    if (!wall_) check_stall(now);
    return rt_.state() != RunState::failed;
  }

  /// Lockstep: every participant is there but no tick got done for stall_timeout: fails the run,
  /// naming what each participant behind waits for. A pause for a missing one is not a stall.
  void check_stall(SteadyClock::time_point now) {
    const std::uint64_t done = barrier_done();
    if (done != progress_done_ || std::any_of(lost_.begin(), lost_.end(), [](bool l) { return l; })) {
      progress_done_ = done;
      progress_at_ = now;
      return;
    }
    if (done >= ticks_total_ || now - progress_at_ <= stall_timeout_) return;
    std::string who;
    for (std::size_t i = 0; i < expected_.size(); ++i) {
      if (waiting_for_[i].empty() || done_[i] > done) continue;
      who += "; " + expected_[i].name + " (" + std::to_string(done_[i]) + " ticks done) waits for " + waiting_for_[i];
    }
    rt_.fail("the run stalled: no tick done for " + params::format_double(sc_.recovery.stall_timeout_s) +
             " s (recovery.stall_timeout_s) with every participant there, at tick " + std::to_string(done) +
             (who.empty() ? std::string("; nobody says what it waits for") : who) + "; giving up",
             service::kExitFatal);  // restarting the clock would not mend it
  }

  void publish_tick(std::uint64_t k) {
    tick_.tick = k;
    tick_.t_s = static_cast<double>(k) * sc_.dt_s;
    tick_writer_.write(tick_);
  }

  /// Releases every tick that may run now. Tick{k} releases all ticks up to k, so when several
  /// may go at once only the newest is published: each Tick is a sample every aircraft takes.
  void release(SteadyClock::time_point now) {
    std::uint64_t until = next_tick_;  // release ticks next_tick_ .. until - 1
    if (wall_) {
      // Paced by the wall clock, no barrier; catch up at once if we were held up.
      while (until < ticks_total_ && tick_time(until) <= now) ++until;
    } else if (std::none_of(lost_.begin(), lost_.end(), [](bool l) { return l; })) {
      // Tick k once every barrier participant has done k + 1 - W; none while one is missing.
      until = std::max(until, std::min(ticks_total_, barrier_done() + window_));
    }
    if (until > next_tick_) {
      publish_tick(until - 1);
      next_tick_ = until;
    }
    rt_.progress().set(barrier_done());
  }

  bool finished(SteadyClock::time_point now) const {
    if (next_tick_ < ticks_total_) return false;
    if (barrier_done() >= ticks_total_) return true;
    return wall_ && now >= tick_time(ticks_total_ - 1) + kWallEndGrace;
  }

  void stop() {
    control_.write({dds::run_command::stop, ticks_total_ - 1});
    print_progress(SteadyClock::now(), true);
    std::fprintf(out_, "done\n");
    std::fflush(out_);
    const double run_s = std::chrono::duration<double>(SteadyClock::now() - wall_start_).count();
    std::fprintf(stderr, "%s: %llu ticks in %.3f s (%.0f ticks/s)\n", rt_.who().c_str(),
                 static_cast<unsigned long long>(ticks_total_), run_s, static_cast<double>(ticks_total_) / run_s);
  }

  void print_progress(SteadyClock::time_point now, bool force) {
    const std::uint64_t done = std::min(barrier_done(), ticks_total_);
    if (!force && (done == printed_ || now < next_print_)) return;
    std::fprintf(out_, "progress %llu/%llu\n", static_cast<unsigned long long>(done),
                 static_cast<unsigned long long>(ticks_total_));
    std::fflush(out_);
    printed_ = done;
    next_print_ = now + kProgressEvery;
  }

  const config::Scenario& sc_;
  std::uint64_t ticks_total_;
  std::uint64_t window_;
  bool wall_;
  std::FILE* out_;
  std::vector<service::ExpectedParticipant> expected_;
  std::unordered_map<std::string, std::size_t> by_name_;
  std::vector<std::uint64_t> done_;
  std::vector<bool> seen_;
  std::vector<SteadyClock::time_point> heard_at_;  ///< when each participant's Progress last came
  std::vector<bool> lost_;                         ///< silent for kPeerSilence: missing (lockstep)
  std::vector<std::string> waiting_for_;           ///< what each said it waits for, last
  std::vector<SteadyClock::time_point> silent_since_;  ///< a missing one: when it was last heard before
  SteadyClock::duration missing_timeout_;
  SteadyClock::duration stall_timeout_;
  std::uint64_t progress_done_ = 0;                ///< barrier_done() when last looked
  SteadyClock::time_point progress_at_{};          ///< when it last changed (or a pause ended)
  service::ServiceRuntime rt_;
  dds::Writer<dds::ClockTick> tick_writer_;
  dds::Writer<dds::RunControl> control_;
  dds::Reader<dds::Progress> progress_in_;
  dds::ClockTick tick_;
  Phase phase_ = Phase::waiting;
  SteadyClock::time_point wall_start_{};
  SteadyClock::time_point next_control_repeat_{};
  std::uint64_t next_tick_ = 0;
  std::uint64_t printed_ = std::numeric_limits<std::uint64_t>::max();
  SteadyClock::time_point next_print_{};
};

}  // namespace

int run_clock(const service::ServiceContext& ctx, int shards, int window, std::FILE* out) {
  if (shards < 1) throw service::UsageError("--shards " + std::to_string(shards) + ": must be at least 1");
  if (window < 1 || window > kMaxWindow)
    throw service::UsageError("--window " + std::to_string(window) + ": must be 1.." + std::to_string(kMaxWindow));
  return ClockNode(ctx, shards, window, out).run();
}

}  // namespace upwash::clock
