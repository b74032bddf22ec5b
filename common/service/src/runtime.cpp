#include "upwash/service/runtime.hpp"

#include <algorithm>
#include <cstdio>

#include "upwash/params/numbers.hpp"
#include "upwash/service/names.hpp"
#include "upwash/service/shutdown.hpp"

namespace upwash::service {
namespace {

using namespace std::chrono_literals;

/// How often announce_ready() looks at the matched counts (start-up only, not the hot path).
constexpr auto kReadyPoll = 5ms;
/// When announce_ready() first says what it still waits for, and how often after that.
constexpr auto kFirstWaitingNote = 5s;
constexpr auto kWaitingNoteEvery = 30s;

}  // namespace

dds::QosOptions qos_options(const config::Scenario& /*scenario*/) {
  // The same for both clocks: no deadline (lockstep ticks take as long as the slowest process;
  // wall-clock lateness is judged per tick by the follower, docs/PROTOCOL.md), the layer's 1 s
  // liveliness lease. Every process must agree, which deriving it here guarantees.
  return dds::QosOptions{};
}

ServiceRuntime::ServiceRuntime(const ServiceContext& context, std::string name)
    : context_(context),
      name_(std::move(name)),
      who_(context.program + " " + name_),
      identity_(own_identity(context.run_id, context.scenario)),
      participant_(dds::ParticipantOptions{context.domain, name_, qos_options(context.scenario), context.run_id,
                                           encode(identity_)}),
      waitset_(participant_),
      // Wall clock: the clock waits for nobody until the end, so Progress need not be per tick.
      progress_(participant_, name_, context.scenario.clock == config::ClockMode::Wall),
      run_control_(participant_),
      invalid_(who_) {
  Shutdown::attach(waitset_);
  run_control_samples_.reserve(4);
}

ServiceRuntime::~ServiceRuntime() { Shutdown::detach(waitset_); }

void ServiceRuntime::require_matched(const dds::WriterBase& writer, int readers) {
  requirements_.push_back({&writer, nullptr, readers});
}

void ServiceRuntime::require_matched(const dds::ReaderBase& reader, int writers) {
  requirements_.push_back({nullptr, &reader, writers});
}

std::string ServiceRuntime::missing_matches() const {
  std::string missing;
  for (const Requirement& r : requirements_) {
    const int have = r.writer ? r.writer->status().matched_readers : r.reader->status().matched_writers;
    if (have >= r.count) continue;
    if (!missing.empty()) missing += ", ";
    const std::string_view topic = r.writer ? r.writer->topic_name() : r.reader->topic_name();
    missing += std::string(topic) + (r.writer ? " writer has " : " reader has ") + std::to_string(have) + " of " +
               std::to_string(r.count) + (r.writer ? " readers" : " writers");
  }
  return missing;
}

bool ServiceRuntime::announce_ready() {
  const auto t0 = SteadyClock::now();
  auto next_note = t0 + kFirstWaitingNote;
  for (;;) {
    if (Shutdown::requested()) {
      state_ = RunState::interrupted;
      return false;
    }
    const auto now = SteadyClock::now();
    check_identities(now);
    if (state_ == RunState::failed) return false;
    const std::string missing = missing_matches();
    if (missing.empty()) break;
    if (now >= next_note) {
      std::fprintf(stderr, "%s: waiting for peers: %s\n", who_.c_str(), missing.c_str());
      next_note = now + kWaitingNoteEvery;
    }
    Shutdown::sleep_for(kReadyPoll);
  }
  // Matched means discovered: whoever this process must meet has announced its identity by now.
  next_identity_check_ = {};
  check_identities(SteadyClock::now());
  if (state_ == RunState::failed) return false;
  progress_.publish(progress_.tick_done());  // 0, or where a resumed process is
  next_housekeeping_ = SteadyClock::now() + kHousekeepingPeriod;
  return true;
}

RunState ServiceRuntime::run(const Step& step, const Deadline& deadline) {
  step_ = step;
  deadline_ = deadline;
  for (dds::ReaderBase* r : step_readers_) r->on_data_available([this] { request_step(); });
  request_step();  // whatever arrived before
  for (;;) {
    SteadyClock::time_point now;
    SteadyClock::time_point until;
    {
      std::lock_guard lock(step_mutex_);
      now = SteadyClock::now();
      if (now >= next_housekeeping_) housekeeping(now);
      if (state_ == RunState::running && Shutdown::requested()) state_ = RunState::interrupted;
      if (state_ != RunState::running) break;
      progress_.publish_due(now);
      until = std::min({node_deadline(), next_housekeeping_, progress_.next_due()});
      planned_wake_ = until;
    }
    if (until > now) waitset_.wait(until - now);  // only wake() and signals end it early
    // Each wake of this thread runs the step too: for the node's deadline, and for samples on
    // readers not named in step_on() that no later sample will come to take.
    request_step();
  }
  // Removing a callback waits for a call in progress, so no step runs once this is done.
  for (dds::ReaderBase* r : step_readers_) r->on_data_available({});
  return state_;
}

void ServiceRuntime::request_step() {
  // Whoever holds the lock runs the step again when asked while it ran: no request is lost, and
  // a vendor thread never waits for the lock (it might hold a vendor lock the holder needs).
  step_requested_.store(true);
  while (step_requested_.load()) {
    std::unique_lock lock(step_mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;
    step_requested_.store(false);
    if (state_ != RunState::running) continue;
    if (!step_() && state_ == RunState::running) state_ = RunState::stopped;
    // run()'s thread sleeps until planned_wake_: tell it when that is now too late.
    if (state_ != RunState::running || node_deadline() < planned_wake_) waitset_.wake();
  }
}

void ServiceRuntime::housekeeping(SteadyClock::time_point now) {
  next_housekeeping_ = now + kHousekeepingPeriod;
  run_control_samples_.clear();
  run_control_.take(run_control_samples_);
  for (const dds::RunControl& c : run_control_samples_) {
    last_run_control_ = now;
    if (c.command == dds::run_command::start) {
      started_ = true;
    } else if (c.command == dds::run_command::stop) {
      started_ = true;
      if (state_ == RunState::running) state_ = RunState::stopped;
    }
  }
  check_identities(now);
  if (!started_ || state_ != RunState::running) return;
  if (repeat_) {
    if (progress_.tick_done() != repeat_seen_done_) {
      repeat_seen_done_ = progress_.tick_done();
      repeat_due_ = now + kRepeatWhileWaiting;
    } else if (now >= repeat_due_) {
      repeat_();
      repeat_due_ = now + kRepeatWhileWaiting;
    }
  }
  const auto silent = now - last_run_control_;
  if (context_.scenario.clock == config::ClockMode::Wall) {
    if (silent > kPeerSilence)
      peer_lost("heard nothing from the clock for " + std::to_string(kPeerSilence.count()) +
                " ms after the start (its process died or stopped answering)");
    return;
  }
  // Lockstep: a missing clock pauses the run (nothing is released without it) until it is back,
  // restarted, or recovery.missing_timeout_s has passed, like any missing participant.
  const double missing_timeout_s = context_.scenario.recovery.missing_timeout_s;
  if (silent > std::chrono::duration<double>(missing_timeout_s)) {
    fail("heard nothing from the clock for " + params::format_double(missing_timeout_s) +
         " s after the start (recovery.missing_timeout_s: it died or hangs and did not come back); giving up");
  } else if (silent > kPeerSilence && !clock_missing_) {
    clock_missing_ = true;
    std::fprintf(stderr, "%s: heard nothing from the clock for %lld ms; waiting for it, at most %.1f s\n", who_.c_str(),
                 static_cast<long long>(kPeerSilence.count()), missing_timeout_s);
  } else if (silent <= kPeerSilence && clock_missing_) {
    clock_missing_ = false;
    std::fprintf(stderr, "%s: the clock is back\n", who_.c_str());
  }
}

void ServiceRuntime::check_identities(SteadyClock::time_point now) {
  if (now < next_identity_check_) return;
  next_identity_check_ = now + kIdentityCheck;
  const bool i_am_clock = name_ == kClockName;
  std::string clock_conflict;  // why a clock of this run cannot run with this process
  bool clock_agrees = false;
  for (const dds::PeerParticipant& peer : participant_.peers()) {
    const std::optional<Identity> theirs = parse_identity(peer.user_data);
    if (!theirs || theirs->run_id != identity_.run_id) continue;  // not ours, or another run
    const std::string why = conflict(identity_, *theirs);
    if (why.empty()) {
      members_[peer.name] = *theirs;
      if (peer.name == kClockName) clock_agrees = true;
    } else if (i_am_clock) {
      if (refused_.emplace(peer.name, theirs->pid).second)
        std::fprintf(stderr, "%s: refusing %s (pid %lld, %s %s, git %s): %s; it is not part of this run\n",
                     who_.c_str(), peer.name.c_str(), static_cast<long long>(theirs->pid), theirs->vendor.c_str(),
                     theirs->vendor_version.c_str(), theirs->git_revision.c_str(), why.c_str());
    } else if (peer.name == kClockName) {
      clock_conflict = why;
    }
  }
  if (!clock_conflict.empty() && !clock_agrees) {
    // Stay discoverable a little longer, so that the run's clock, which looks every
    // kIdentityCheck, sees this participant and names it in its log before it is gone.
    Shutdown::sleep_for(2 * kIdentityCheck);
    fail("refused by run " + (identity_.run_id.empty() ? std::string("(no run id)") : identity_.run_id) +
             ": its clock announces " + clock_conflict + "; this process does not join it",
         kExitFatal);
  }
}

void ServiceRuntime::peer_lost(const std::string& what) {
  if (!peer_loss_noted_) {
    std::fprintf(stderr, "%s: %s; going on\n", who_.c_str(), what.c_str());
    peer_loss_noted_ = true;
  }
}

void ServiceRuntime::fail(const std::string& reason, int code) {
  if (state_ == RunState::failed) return;
  failure_code_ = code;
  std::fprintf(stderr, "%s: %s\n", who_.c_str(), reason.c_str());
  state_ = RunState::failed;
}

int ServiceRuntime::exit_code() {
  invalid_.report();
  return state_ == RunState::failed ? failure_code_ : kExitOk;
}

}  // namespace upwash::service
