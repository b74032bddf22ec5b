#include "uav_node.hpp"

#include <array>
#include <chrono>
#include <memory>
#include <utility>

#include "upwash/dds/dds.hpp"
#include "upwash/flight/fail_safe.hpp"
#include "upwash/params/numbers.hpp"
#include "upwash/service/checks.hpp"
#include "upwash/service/journal.hpp"
#include "upwash/service/names.hpp"
#include "upwash/service/runtime.hpp"
#include "upwash/service/wire_adapter.hpp"
#include "upwash/sim/factory.hpp"

namespace upwash::uav {
namespace {

using namespace std::chrono_literals;
using service::Invalid;
using service::SteadyClock;

/// A follower resends its DragRequest this often until the reply comes (docs/PROTOCOL.md step 4):
/// the first request after discovery may be lost ("matched is not ready", DDS-NOTES.md).
constexpr auto kRequestResend = 200ms;

std::string tick_text(std::uint64_t tick) { return "tick " + std::to_string(tick); }

/// A leader's journal record: the tick whose Pose it published.
struct LeaderRecord {
  std::uint64_t tick;
};

/// A follower's journal record of one tick it flew: what it flew with and what it measured, so a
/// restart can replay its aircraft (autopilot and reference filter) and its noise stream exactly.
struct FollowerRecord {
  std::uint64_t tick;
  double command_y_m, command_z_m;  ///< the command it flew with
  std::uint64_t command_tick;       ///< wall clock: the tick of that command
  std::uint64_t ahead_tick;         ///< the followed aircraft's pose it flew relative to, and its tick
  double ahead_x_m, ahead_y_m, ahead_z_m, ahead_yaw_rad, ahead_vx_mps, ahead_vy_mps, ahead_vz_mps;
  std::uint8_t requested;  ///< it asked for its drag (every lockstep tick; not a wall-clock skip)
  std::uint8_t measured;   ///< the reply came in time and it measured
  std::uint8_t late;       ///< wall clock: not a tick flown but the measurement of an earlier one's reply
  double delta_cd;         ///< the reply's dCD it measured
  double delta_cl;         ///< and its dCL (for the sample republished on a resume)
};

dds::AircraftInfo aircraft_info(const std::string& id, dds::AircraftRole role, const std::string& leader_id,
                                const aero::AircraftParams& a) {
  dds::AircraftInfo info;
  info.id = id;
  info.role = role;
  info.leader_id = leader_id;
  service::to_message(a, info);
  return info;
}

/// The clock's Tick samples as one aircraft takes them: which ticks may be computed.
class TickIntake {
 public:
  explicit TickIntake(service::ServiceRuntime& rt) : rt_(rt), reader_(rt.participant()), ticks_(rt.scenario().ticks()) {
    rt.step_on(reader_);
  }

  /// Takes what arrived; afterwards ticks 0 .. released() - 1 may be computed.
  void take() {
    reader_.take_each([this](const dds::ClockTick& t) {
      const auto detail = [&] { return tick_text(t.tick); };
      if (!service::finite(t)) {
        rt_.invalid().drop(Invalid::non_finite, dds::Topic::ClockTick, detail);
      } else if (t.final_tick != ticks_ - 1) {
        rt_.invalid().drop(Invalid::mismatch, dds::Topic::ClockTick, [&] {
          return "final tick " + std::to_string(t.final_tick) + ", the scenario's is " + std::to_string(ticks_ - 1);
        });
      } else if (t.tick >= ticks_) {
        rt_.invalid().drop(Invalid::future_tick, dds::Topic::ClockTick, detail);
      } else if (t.tick < released_) {
        rt_.invalid().drop(Invalid::past_tick, dds::Topic::ClockTick, detail);
      } else {
        released_ = t.tick + 1;
      }
    });
  }
  /// Number of ticks released so far.
  [[nodiscard]] std::uint64_t released() const noexcept { return released_; }

 private:
  service::ServiceRuntime& rt_;
  dds::Reader<dds::ClockTick> reader_;
  std::uint64_t ticks_;
  std::uint64_t released_ = 0;
};

/// What the leader and a follower share: the participant, AircraftInfo, the Pose stream, the
/// ticks and the faults.
class AircraftLink {
 public:
  AircraftLink(const service::ServiceContext& ctx, const std::string& id, const dds::AircraftInfo& info,
               const Fault& fault)
      : rt_(ctx, service::uav_name(id)),
        info_(rt_.participant()),
        poses_(rt_.participant(), dds::EndpointOptions{service::aircraft_partition(id)}),
        ticks_(rt_),
        faults_(rt_.participant(), ctx.scenario, id, fault, rt_.who()),
        info_sample_(info) {
    info_.write(info);  // transient-local: late joiners get it too (and the repeats, for Fast DDS)
    pose_.id = id;
    // Who reads our poses: the recorder, the wake-field service when there is a follower, and
    // every follower that flies behind us.
    const config::Scenario& sc = ctx.scenario;
    int readers = sc.followers.empty() ? 1 : 2;
    for (const config::FollowerSpec& f : sc.followers) readers += f.follows == id ? 1 : 0;
    rt_.require_matched(poses_, readers);
  }

  [[nodiscard]] service::ServiceRuntime& runtime() noexcept { return rt_; }
  [[nodiscard]] TickIntake& ticks() noexcept { return ticks_; }
  [[nodiscard]] const TickIntake& ticks() const noexcept { return ticks_; }

  /// AircraftInfo again (a repeat while the run waits: ServiceRuntime::repeat_while_waiting).
  void republish_info() { info_.write(info_sample_); }

  /// Injects the faults due at `tick`, then publishes the aircraft's state at it.
  void publish_pose(std::uint64_t tick, double t_s, const flight::AircraftState& state) {
    if (!faults_.before_pose(tick, t_s)) return;
    pose_.tick = tick;
    pose_.t_s = t_s;
    service::to_message(state.pose, state.velocity_mps, pose_);
    poses_.write(pose_);
  }

 private:
  service::ServiceRuntime rt_;
  dds::Writer<dds::AircraftInfo> info_;
  dds::Writer<dds::Pose> poses_;
  TickIntake ticks_;
  FaultInjector faults_;
  dds::AircraftInfo info_sample_;
  dds::Pose pose_;
};

/// A leader: flies its path, one Pose per released tick.
class LeaderNode {
 public:
  LeaderNode(const service::ServiceContext& ctx, const config::LeaderSpec& leader, const Fault& fault)
      : sc_(ctx.scenario),
        path_(sim::make_leader_path(leader)),
        link_(ctx, leader.id, aircraft_info(leader.id, dds::AircraftRole::leader, "", leader.aircraft), fault),
        journal_(ctx, link_.runtime().name()) {
    // A restart goes on after the last tick it published (a pose is a function of its tick).
    for (const LeaderRecord& r : journal_.replay()) next_ = r.tick + 1;
    journal_.release_replay();
    link_.runtime().progress().set(next_);
    link_.runtime().progress().describe_wait([this] { return next_ < sc_.ticks() ? "Tick " + std::to_string(next_) : ""; });
  }

  /// Publishes Pose(k) for every released tick k until the run stops; returns the exit code.
  int run() {
    service::ServiceRuntime& rt = link_.runtime();
    if (!rt.announce_ready()) return rt.exit_code();
    // Resumed: our history died with us, so a reader that died with us too (a follower, the
    // recorder) would never get our recent poses: published again (the readers drop repeats);
    // and again whenever the run waits (ServiceRuntime::repeat_while_waiting).
    publish_recent();
    rt.repeat_while_waiting([this] { publish_recent(); });
    rt.run([this, &rt] {
      link_.ticks().take();
      for (; next_ < link_.ticks().released(); ++next_) {
        const double t = static_cast<double>(next_) * sc_.dt_s;  // as run_scenario computes it
        journal_.append({next_});  // first: the restart publishes it again if we die before
        link_.publish_pose(next_, t, flight::path_state(*path_, next_, sc_.dt_s));
      }
      rt.progress().set(next_);  // not in the clock's barrier: carried by the repeats only
      return true;
    });
    return rt.exit_code();
  }

 private:
  /// The last kTickHistoryDepth poses (and AircraftInfo), again.
  void publish_recent() {
    link_.republish_info();
    for (std::uint64_t k = next_ - std::min<std::uint64_t>(next_, dds::kTickHistoryDepth); k < next_; ++k)
      link_.publish_pose(k, static_cast<double>(k) * sc_.dt_s, flight::path_state(*path_, k, sc_.dt_s));
  }

  const config::Scenario& sc_;
  std::unique_ptr<flight::LeaderPath> path_;
  AircraftLink link_;
  service::JournalOf<LeaderRecord> journal_;
  std::uint64_t next_ = 0;
};

/// The Pose of the aircraft a follower flies behind, tick by tick: it flies to tick k relative to
/// that aircraft's Pose(k - 1) (docs/PROTOCOL.md step 3), as run_scenario does.
class FollowedIntake {
 public:
  FollowedIntake(service::ServiceRuntime& rt, const config::Scenario& sc, std::size_t follower,
                 const flight::AircraftState& start)
      : rt_(rt),
        id_(sc.followers[follower].follows),
        ticks_(sc.ticks()),
        reader_(rt.participant(), dds::EndpointOptions{service::aircraft_partition(id_)}) {
    ring_[0] = start_ = {0, start};  // tick 0 is known from the scenario
    rt.step_on(reader_);
    rt.require_matched(reader_, 1);
  }

  /// Takes what arrived.
  void take() {
    reader_.take_each([this](const dds::Pose& p) {
      const auto detail = [&] { return p.id + " " + tick_text(p.tick); };
      if (p.id != id_) return rt_.invalid().drop(Invalid::mismatch, dds::Topic::Pose, detail);
      if (!service::finite(p)) return rt_.invalid().drop(Invalid::non_finite, dds::Topic::Pose, detail);
      if (p.tick >= ticks_) return rt_.invalid().drop(Invalid::future_tick, dds::Topic::Pose, detail);
      Slot& s = ring_[p.tick % kRing];
      if (s.tick != kNone && p.tick <= s.tick) return;  // a repeat or one overtaken (wall clock)
      s = {p.tick, {service::from_message(p), service::velocity_from_message(p)}};
    });
  }
  /// Whether Pose(tick) is held.
  [[nodiscard]] bool has(std::uint64_t tick) const noexcept { return ring_[tick % kRing].tick == tick; }
  /// The newest Pose held up to `tick` (at worst the start) and its tick.
  [[nodiscard]] std::pair<std::uint64_t, flight::AircraftState> newest_up_to(std::uint64_t tick) const {
    const Slot* best = &start_;
    for (const Slot& s : ring_)
      if (s.tick != kNone && s.tick <= tick && s.tick > best->tick) best = &s;
    return {best->tick, best->state};
  }

 private:
  static constexpr std::uint64_t kNone = ~std::uint64_t{0};
  static constexpr std::size_t kRing = dds::kPerTickHistoryDepth;
  struct Slot {
    std::uint64_t tick = kNone;
    flight::AircraftState state;
  };
  service::ServiceRuntime& rt_;
  std::string id_;
  std::uint64_t ticks_;
  dds::Reader<dds::Pose> reader_;
  std::array<Slot, kRing> ring_{};
  Slot start_;
};

/// The fail-safe's settings for follower `spec` of `sc`.
flight::FailSafeParams fail_safe_params(const config::Scenario& sc, const config::FollowerSpec& spec) {
  flight::FailSafeParams p;
  p.hold_after_s = sc.recovery.hold_after_s;
  p.stand_off_after_s = sc.recovery.stand_off_after_s;
  p.outboard_m = sc.recovery.stand_off_outboard_b * sc.span_m();
  p.rate_mps = sc.recovery.stand_off_rate_mps;
  p.y_min_m = spec.envelope.y_min_m;
  p.y_max_m = spec.envelope.y_max_m;
  return p;
}

/// A follower: steps with its ESC's command, asks the wake field for its drag, measures it.
class FollowerNode {
 public:
  FollowerNode(const service::ServiceContext& ctx, std::size_t follower, const Fault& fault)
      : sc_(ctx.scenario),
        spec_(sc_.followers[follower]),
        follower_(static_cast<int>(follower)),
        index_(sc_),
        wall_(sc_.clock == config::ClockMode::Wall),
        start_(sim::initial_states(sc_)),
        aircraft_(sim::make_follower(sc_, follower, start_)),
        link_(ctx, spec_.id, aircraft_info(spec_.id, dds::AircraftRole::follower, spec_.follows, spec_.aircraft),
              fault),
        followed_(link_.runtime(), sc_, follower, start_[sc_.followed_member(follower)]),
        requests_(link_.runtime().participant()),
        samples_(link_.runtime().participant(), dds::EndpointOptions{service::follower_partition(spec_.id)}),
        commands_(link_.runtime().participant(), dds::EndpointOptions{service::follower_partition(spec_.id)}),
        replies_(link_.runtime().participant(), dds::EndpointOptions{dds::reply_partition(spec_.id)}),
        status_(link_.runtime().participant(), dds::EndpointOptions{service::follower_partition(spec_.id)}),
        journal_(ctx, link_.runtime().name()),
        fail_safe_(fail_safe_params(sc_, spec_), sc_.dt_s),
        latest_command_m_(spec_.start_m.y(), spec_.start_m.z()) {
    service::ServiceRuntime& rt = link_.runtime();
    rt.require_matched(samples_, 2);   // its ESC and the recorder
    rt.require_matched(requests_, 1);  // a wake-field shard (the resend covers which one)
    rt.step_on(commands_);
    rt.step_on(replies_);
    request_.follower_id = spec_.id;
    sample_.follower_id = spec_.id;
    rt.progress().describe_wait([this] { return wait_reason(); });
    resume();
  }

  /// Computes every released tick as soon as its command is there, until the run stops.
  int run() {
    service::ServiceRuntime& rt = link_.runtime();
    if (!rt.announce_ready()) return rt.exit_code();
    republish();
    rt.repeat_while_waiting([this] { republish(); });
    if (next_ == 0) {  // normal, flying to its start offset
      flown_.command_y_m = latest_command_m_.x();
      flown_.command_z_m = latest_command_m_.y();
      publish_status(0);
    }
    rt.run([this] { return step(); }, [this] { return deadline(); });
    if (wall_)
      std::fprintf(stderr,
                   "%s: %llu of %llu ticks measured (reply age p50 %llu, p99 %llu ticks); %llu replies and %llu "
                   "commands older than max_age_s dropped; %llu ticks skipped to catch up\n",
                   rt.who().c_str(), static_cast<unsigned long long>(measured_), static_cast<unsigned long long>(next_),
                   static_cast<unsigned long long>(reply_age_quantile(0.5)),
                   static_cast<unsigned long long>(reply_age_quantile(0.99)),
                   static_cast<unsigned long long>(late_replies_), static_cast<unsigned long long>(stale_commands_),
                   static_cast<unsigned long long>(skipped_));
    return rt.exit_code();
  }

 private:
  /// Takes what arrived and computes every tick it can.
  bool step() {
    link_.ticks().take();
    followed_.take();
    take_commands();
    take_replies();
    const auto now = SteadyClock::now();
    if (awaiting_reply_ && now >= resend_at_) {  // lockstep: the request or its reply was lost
      requests_.write(request_);
      resend_at_ = now + kRequestResend;
    }
    // Wall clock: behind the clock, fly through the ticks whose reply would come too old to be
    // measured (max_age_s), without asking; ask at the others, as their replies are still used.
    if (wall_)
      while (next_ + 1 < link_.ticks().released() && too_old(next_)) skip_tick(next_);
    while (!awaiting_reply_ && can_begin(next_)) begin_tick(next_, now);
    return true;
  }

  /// A restart: flies the journalled ticks again (no publishing: they were published then) and
  /// measures where it measured, so that aircraft, reference filter, noise stream, request ids and
  /// command are exactly as they were. The tick after the last journalled one is flown anew, its
  /// inputs coming from the peers' history; whatever of it the dead process had published, it
  /// publishes again, the same bits, and the readers drop the repeats.
  void resume() {
    for (const FollowerRecord& r : journal_.replay()) {
      if (r.late) {  // wall clock: a reply measured after its tick
        const double cost = aircraft_->measure(r.delta_cd);
        if (Republished& out = recent_[r.tick % recent_.size()]; out.record.tick == r.tick) out.add_measurement(r, cost);
        continue;
      }
      if (r.tick >= 1) {
        const flight::AircraftState ahead{{{r.ahead_x_m, r.ahead_y_m, r.ahead_z_m}, r.ahead_yaw_rad},
                                          {r.ahead_vx_mps, r.ahead_vy_mps, r.ahead_vz_mps}};
        latest_command_m_ = {r.command_y_m, r.command_z_m};
        aircraft_->step(latest_command_m_, flight::predict_pose(ahead, r.ahead_tick, r.tick, sc_.dt_s),
                        ahead.velocity_mps, sc_.dt_s);
      }
      Republished& out = recent_[r.tick % recent_.size()];
      out = {r, aircraft_->state(), aircraft_->relative_position(), 0.0};
      if (r.measured) out.cost = aircraft_->measure(r.delta_cd);
      latest_command_tick_ = r.command_tick;
      next_request_id_ += r.requested;
      current_ = r.tick;
      next_ = r.tick + 1;
    }
    journal_.release_replay();
    link_.runtime().progress().set(next_);
    if (next_ > 0)
      std::fprintf(stderr, "%s: resumed at tick %llu\n", link_.runtime().who().c_str(),
                   static_cast<unsigned long long>(next_));
  }

  /// Publishes the recent ticks' Poses and DragSamples again (and the Pose of a tick whose reply
  /// it awaits): after a resume, as our history died with us, so a reader that died with us too
  /// (our ESC, a follower behind us, the recorder) would never get them; and whenever the run
  /// waits (ServiceRuntime::repeat_while_waiting). The readers drop the repeats.
  void republish() {
    link_.republish_info();
    if (awaiting_reply_)
      link_.publish_pose(current_, static_cast<double>(current_) * sc_.dt_s, aircraft_->state());
    for (std::uint64_t k = next_ - std::min<std::uint64_t>(next_, recent_.size()); k < next_; ++k) {
      const Republished& r = recent_[k % recent_.size()];
      if (r.record.tick != k || (k == current_ && awaiting_reply_)) continue;
      const double t_s = static_cast<double>(k) * sc_.dt_s;
      link_.publish_pose(k, t_s, r.state);
      if (!r.record.measured) continue;
      sample_.tick = k;
      sample_.t_s = t_s;
      service::to_message(r.relative_m, r.cost, aero::InducedCoefficients{r.record.delta_cl, r.record.delta_cd},
                          sample_);
      samples_.write(sample_);
    }
  }

  /// FollowerStatus: the mode entered at tick k and the offset flown then.
  void publish_status(std::uint64_t k) {
    dds::FollowerStatus s;
    s.follower_id = spec_.id;
    s.tick = k;
    s.t_s = static_cast<double>(k) * sc_.dt_s;
    s.mode = static_cast<std::int32_t>(fail_safe_.mode());
    s.command_y_m = flown_.command_y_m;
    s.command_z_m = flown_.command_z_m;
    status_.write(s);
  }

  /// Journals the tick flown last (flown_), once its outcome is known.
  void journal_tick(bool requested, bool measured, double delta_cd, double delta_cl = 0.0) {
    flown_.requested = requested ? 1 : 0;
    flown_.measured = measured ? 1 : 0;
    flown_.delta_cd = delta_cd;
    flown_.delta_cl = delta_cl;
    journal_.append(flown_);
  }

  /// What the next tick waits for, in words (docs/PROTOCOL.md step 4), for a stalled run's report.
  std::string wait_reason() const {
    if (awaiting_reply_) return "DragReply(" + spec_.id + ", " + tick_text(current_) + ")";
    if (next_ >= sc_.ticks()) return "";
    if (next_ >= link_.ticks().released()) return "Tick " + std::to_string(next_);
    if (next_ == 0 || wall_) return "";
    if (!command_for_next_) return "EscCommand(" + spec_.id + ", " + tick_text(next_) + ")";
    if (!followed_.has(next_ - 1)) return "Pose(" + spec_.follows + ", " + tick_text(next_ - 1) + ")";
    return "";
  }

  SteadyClock::time_point deadline() const {
    return awaiting_reply_ ? resend_at_ : SteadyClock::time_point::max();  // lockstep only
  }

  bool can_begin(std::uint64_t k) const {
    if (k >= link_.ticks().released()) return false;
    // Lockstep: EscCommand(k) and the followed aircraft's Pose(k - 1) are needed for k >= 1.
    return k == 0 || wall_ || (command_for_next_ && followed_.has(k - 1));
  }

  void take_commands() {
    commands_.take_each([this](const dds::EscCommand& c) {
      const int f = index_.find_follower(c.follower_id);
      const auto detail = [&] { return c.follower_id + " " + tick_text(c.tick); };
      service::InvalidData& invalid = link_.runtime().invalid();
      if (f < 0) {
        invalid.drop(Invalid::unknown_id, dds::Topic::EscCommand, detail);
      } else if (f != follower_) {  // in our partition, but for another follower
        invalid.drop(Invalid::mismatch, dds::Topic::EscCommand, detail);
      } else if (!service::finite(c)) {
        invalid.drop(Invalid::non_finite, dds::Topic::EscCommand, detail);
      } else if (c.tick > next_) {  // the ESC answers tick k's sample with the command for k + 1
        invalid.drop(Invalid::future_tick, dds::Topic::EscCommand, detail);
      } else if (wall_ ? c.tick <= latest_command_tick_ : (c.tick == 0 || c.tick < next_ || command_for_next_)) {
        invalid.drop(Invalid::past_tick, dds::Topic::EscCommand, detail);
      } else if (wall_ && too_old(c.tick - 1)) {  // it answers the sample of tick c.tick - 1
        ++stale_commands_;
        invalid.drop(Invalid::late, dds::Topic::EscCommand, detail);
      } else if (wall_) {
        latest_command_m_ = service::from_message(c);  // hold-last: the newest command wins
        latest_command_tick_ = c.tick;
        // Fresh as of the sample it answers (tick c.tick - 1), not as of its arrival: a restarted
        // ESC publishes its last commands again (publish_recent), and one this aircraft had missed
        // must not look like the ESC's return (CI, 2026-12-19: rejoined 79 ms before the ESC's
        // first new step).
        command_at_s_ = static_cast<double>(c.tick - 1) * sc_.dt_s;
      } else {
        command_for_next_ = true;
        latest_command_m_ = service::from_message(c);
      }
    });
  }

  void take_replies() {
    replies_.take_each([this](const dds::DragReply& r) {
      const auto detail = [&] { return r.follower_id + " request " + std::to_string(r.request_id); };
      service::InvalidData& invalid = link_.runtime().invalid();
      if (r.follower_id != spec_.id) {
        invalid.drop(Invalid::unsolicited, dds::Topic::DragReply, detail);
      } else if (!service::finite(r)) {
        invalid.drop(Invalid::non_finite, dds::Topic::DragReply, detail);
      } else if (wall_) {
        take_wall_reply(r, detail);
      } else if (awaiting_reply_ && r.request_id == request_.request_id) {
        if (r.tick != request_.tick) {
          invalid.drop(Invalid::mismatch, dds::Topic::DragReply, detail);
        } else if (r.status != dds::drag_status::ok && r.status != dds::drag_status::no_aircraft_ahead) {
          invalid.drop(Invalid::refused, dds::Topic::DragReply, detail);
        } else {
          finish_tick(r);
        }
      } else if (r.request_id >= 1 && r.request_id < next_request_id_) {
        // One we sent: an answer to a resend (already used).
      } else {
        invalid.drop(Invalid::unsolicited, dds::Topic::DragReply, detail);
      }
    });
  }

  /// Wall clock: true when data belonging to tick `tick` is older than recovery.max_age_s now
  /// (now: the newest tick the clock has released to us).
  bool too_old(std::uint64_t tick) const {
    const std::uint64_t now = now_tick();
    return tick < now && static_cast<double>(now - tick) * sc_.dt_s > sc_.recovery.max_age_s;
  }
  /// Wall clock: the newest tick the clock has released to us.
  std::uint64_t now_tick() const {
    const std::uint64_t released = link_.ticks().released();
    return std::max(current_, released > 0 ? released - 1 : 0);
  }
  /// Wall clock: the age in ticks below which `fraction` of the measured replies came.
  std::uint64_t reply_age_quantile(double fraction) const {
    std::uint64_t seen = 0;
    for (std::size_t age = 0; age < reply_age_ticks_.size(); ++age)
      if (seen += reply_age_ticks_[age]; seen > 0 && static_cast<double>(seen) >= static_cast<double>(measured_) * fraction)
        return age;
    return 0;
  }

  /// Wall clock: a reply to any request still outstanding (docs/PROTOCOL.md, "Late data"): the
  /// follower flies on without waiting, and measures a reply when it comes, at the tick it
  /// answers (the offset flown then, its own noise sample), unless it is older than max_age_s.
  template <class Detail>
  void take_wall_reply(const dds::DragReply& r, const Detail& detail) {
    service::InvalidData& invalid = link_.runtime().invalid();
    Outstanding& o = outstanding_[r.tick % outstanding_.size()];
    if (o.tick != r.tick || o.request_id != r.request_id) {
      // Ours but no longer outstanding: more than the window late, or from before a restart.
      if (r.request_id >= 1 && r.request_id < next_request_id_) return invalid.drop(Invalid::late, dds::Topic::DragReply, detail);
      return invalid.drop(Invalid::unsolicited, dds::Topic::DragReply, detail);
    }
    if (o.answered) return;  // a repeat (the shard answers a repeated request again)
    o.answered = true;
    if (r.status != dds::drag_status::ok && r.status != dds::drag_status::no_aircraft_ahead)
      return invalid.drop(Invalid::refused, dds::Topic::DragReply, detail);
    if (too_old(r.tick)) {
      ++late_replies_;
      return invalid.drop(Invalid::late, dds::Topic::DragReply, detail);
    }
    ++reply_age_ticks_[std::min<std::uint64_t>(now_tick() - std::min(now_tick(), r.tick), config::kMaxAgeTicks)];
    const aero::InducedCoefficients truth = service::from_message(r);
    const double cost = aircraft_->measure(truth.delta_cd);  // this follower's noise stream, sample by sample
    FollowerRecord late{};
    late.tick = r.tick;
    late.measured = 1;
    late.late = 1;
    late.delta_cd = truth.delta_cd;
    late.delta_cl = truth.delta_cl;
    journal_.append(late);  // first: republished on a restart
    sample_.tick = r.tick;
    sample_.t_s = static_cast<double>(r.tick) * sc_.dt_s;
    service::to_message(o.relative_m, cost, truth, sample_);
    samples_.write(sample_);
    if (Republished& out = recent_[r.tick % recent_.size()]; out.record.tick == r.tick) out.add_measurement(late, cost);
    reply_at_s_ = std::max(reply_at_s_, sample_.t_s);
    ++measured_;
  }

  /// Wall clock, behind: tick k without a drag request (no sample; we hold the last command).
  void skip_tick(std::uint64_t k) {
    fly_to(k);
    current_ = k;
    next_ = k + 1;
    journal_tick(false, false, 0.0);
    ++skipped_;
    link_.runtime().progress().set(k + 1);
  }

  /// Tick k: fly there, publish the pose, ask for the drag.
  void begin_tick(std::uint64_t k, SteadyClock::time_point now) {
    const aero::AircraftPose pose = fly_to(k);
    request_.tick = k;
    request_.request_id = next_request_id_++;
    service::to_message(pose, request_);
    requests_.write(request_);
    current_ = k;
    next_ = k + 1;
    if (wall_) {  // flies on; the reply is measured whenever it comes (take_wall_reply)
      outstanding_[k % outstanding_.size()] = {k, request_.request_id, relative_m_, false};
      journal_tick(true, false, 0.0);
      recent_[k % recent_.size()] = {flown_, aircraft_->state(), relative_m_, 0.0};
      link_.runtime().progress().set(k + 1);
      return;
    }
    awaiting_reply_ = true;
    resend_at_ = now + kRequestResend;
  }

  /// Steps the aircraft to tick k with the command it holds, relative to the newest Pose of the
  /// aircraft ahead (lockstep: Pose(k - 1)), and publishes Pose(k); returns the pose.
  aero::AircraftPose fly_to(std::uint64_t k) {
    const double dt = sc_.dt_s;
    flown_ = {};
    flown_.tick = k;
    if (k >= 1) {  // the same expressions as run_scenario
      const auto [tick, ahead] = followed_.newest_up_to(k - 1);
      Eigen::Vector2d command_m = latest_command_m_;
      if (wall_) {
        // Wall clock: the fail-safe decides what flies when the inputs are stale or lost.
        const double t_s = static_cast<double>(k) * dt;
        const flight::FollowerMode before = fail_safe_.mode();
        const Eigen::Vector3d at_m = aircraft_->relative_position();
        command_m = fail_safe_.update(t_s, std::min(command_at_s_, reply_at_s_), static_cast<double>(tick) * dt,
                                      latest_command_m_, Eigen::Vector2d(at_m.y(), at_m.z()));
        if (fail_safe_.mode() != before) {
          flown_.command_y_m = command_m.x();
          flown_.command_z_m = command_m.y();
          publish_status(k);
        }
      }
      aircraft_->step(command_m, flight::predict_pose(ahead, tick, k, dt), ahead.velocity_mps, dt);
      flown_.command_y_m = command_m.x();
      flown_.command_z_m = command_m.y();
      flown_.ahead_tick = tick;
      flown_.ahead_x_m = ahead.pose.position_m.x();
      flown_.ahead_y_m = ahead.pose.position_m.y();
      flown_.ahead_z_m = ahead.pose.position_m.z();
      flown_.ahead_yaw_rad = ahead.pose.yaw_rad;
      flown_.ahead_vx_mps = ahead.velocity_mps.x();
      flown_.ahead_vy_mps = ahead.velocity_mps.y();
      flown_.ahead_vz_mps = ahead.velocity_mps.z();
    }
    flown_.command_tick = latest_command_tick_;
    command_for_next_ = false;
    const flight::AircraftState state = aircraft_->state();
    link_.publish_pose(k, static_cast<double>(k) * dt, state);
    relative_m_ = aircraft_->relative_position();
    return state.pose;
  }

  void finish_tick(const dds::DragReply& reply) {
    sample_.tick = current_;
    sample_.t_s = static_cast<double>(current_) * sc_.dt_s;
    const aero::InducedCoefficients truth = service::from_message(reply);
    const double cost = aircraft_->measure(truth.delta_cd);  // this follower's noise stream, tick by tick
    service::to_message(relative_m_, cost, truth, sample_);
    journal_tick(true, true, truth.delta_cd, truth.delta_cl);  // first: republished on a restart
    samples_.write(sample_);
    recent_[current_ % recent_.size()] = {flown_, aircraft_->state(), relative_m_, cost};
    awaiting_reply_ = false;
    link_.runtime().progress().set(current_ + 1);
  }

  const config::Scenario& sc_;
  const config::FollowerSpec& spec_;
  int follower_;
  service::AircraftIndex index_;
  bool wall_;
  std::vector<flight::AircraftState> start_;  ///< every aircraft's state at tick 0
  std::unique_ptr<flight::Follower> aircraft_;
  AircraftLink link_;
  FollowedIntake followed_;
  dds::Writer<dds::DragRequest> requests_;
  dds::Writer<dds::DragSample> samples_;
  dds::Reader<dds::EscCommand> commands_;
  dds::Reader<dds::DragReply> replies_;
  dds::Writer<dds::FollowerStatus> status_;
  service::JournalOf<FollowerRecord> journal_;
  flight::FailSafe fail_safe_;
  double command_at_s_ = 0.0;  ///< wall clock: tick time of the sample the newest command answers
  double reply_at_s_ = 0.0;    ///< wall clock: tick time of the newest reply in time
  FollowerRecord flown_{};  ///< the tick flown last, journalled once its outcome is known
  struct Republished {  ///< a tick's outputs, to publish again
    FollowerRecord record;
    flight::AircraftState state;
    Eigen::Vector3d relative_m;
    double cost;
    /// Wall clock: the measurement `m` (a late record) and its cost, which came after the tick.
    void add_measurement(const FollowerRecord& m, double measured_cost) {
      record.measured = 1;
      record.delta_cd = m.delta_cd;
      record.delta_cl = m.delta_cl;
      cost = measured_cost;
    }
  };
  std::array<Republished, dds::kTickHistoryDepth> recent_{};  ///< the last measured ticks, by tick

  std::uint64_t next_ = 0;     ///< the next tick to begin
  std::uint64_t current_ = 0;  ///< the tick begun last
  bool awaiting_reply_ = false;
  bool command_for_next_ = false;     ///< lockstep: EscCommand(next_) is held in latest_command_m_
  Eigen::Vector2d latest_command_m_;  ///< (y, z) to fly to; the start offset before the first command
  std::uint64_t latest_command_tick_ = 0;
  std::uint64_t next_request_id_ = 1;
  dds::DragRequest request_;  ///< the outstanding request (resent as is)
  dds::DragSample sample_;
  Eigen::Vector3d relative_m_ = Eigen::Vector3d::Zero();
  SteadyClock::time_point resend_at_{};
  /// Wall clock: a request not yet answered, by tick modulo the window (kMaxAgeTicks + 1 ticks,
  /// the most recovery.max_age_s may span).
  struct Outstanding {
    std::uint64_t tick = ~std::uint64_t{0};
    std::uint64_t request_id = 0;
    Eigen::Vector3d relative_m = Eigen::Vector3d::Zero();  ///< the offset flown at that tick
    bool answered = false;
  };
  std::vector<Outstanding> outstanding_ = std::vector<Outstanding>(config::kMaxAgeTicks + 1);
  std::uint64_t measured_ = 0;         ///< wall clock: ticks measured
  std::vector<std::uint64_t> reply_age_ticks_ = std::vector<std::uint64_t>(config::kMaxAgeTicks + 1);  ///< by age
  std::uint64_t late_replies_ = 0;     ///< wall clock: replies older than max_age_s on arrival
  std::uint64_t stale_commands_ = 0;   ///< wall clock: commands older than max_age_s on arrival
  std::uint64_t skipped_ = 0;          ///< wall clock: ticks flown through without a request
};

}  // namespace

Fault parse_fault(const std::string& text) {
  Fault fault;
  if (text.empty()) return fault;
  if (text == "garbage") {
    fault.garbage = true;
    return fault;
  }
  for (auto [prefix, tick] : {std::pair{std::string_view("crash-at="), &fault.crash_at_tick},
                              std::pair{std::string_view("stall-at="), &fault.stall_at_tick}}) {
    if (text.rfind(prefix, 0) != 0) continue;
    try {
      *tick = params::parse_uint(text.substr(prefix.size()));
      return fault;
    } catch (const std::invalid_argument&) {
    }
    throw service::UsageError("--fault " + text + ": TICK must be a tick number");
  }
  throw service::UsageError("--fault " + text + ": unknown fault (valid: garbage, crash-at=TICK, stall-at=TICK)");
}

int run_uav(const service::ServiceContext& ctx, const std::string& id, const Fault& fault) {
  const service::AircraftIndex index(ctx.scenario);
  const int member = index.find(id);
  if (member < 0) throw service::UsageError("--id " + id + ": no such aircraft in " + ctx.scenario_path);
  if (member < static_cast<int>(index.leaders()))
    return LeaderNode(ctx, ctx.scenario.leaders[static_cast<std::size_t>(member)], fault).run();
  return FollowerNode(ctx, static_cast<std::size_t>(member) - index.leaders(), fault).run();
}

}  // namespace upwash::uav
