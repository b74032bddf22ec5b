#include "uav_node.hpp"

#include <chrono>
#include <cstdlib>
#include <limits>
#include <memory>
#include <vector>

#include "upwash/dds/dds.hpp"
#include "upwash/params/numbers.hpp"
#include "upwash/service/checks.hpp"
#include "upwash/service/names.hpp"
#include "upwash/service/runtime.hpp"
#include "upwash/sim/factory.hpp"

namespace upwash::uav {
namespace {

using namespace std::chrono_literals;
using service::Invalid;
using service::SteadyClock;

/// A follower resends its DragRequest this often until the reply comes (docs/PROTOCOL.md step 4):
/// the first request after discovery may be lost ("matched is not ready", DDS-NOTES.md).
constexpr auto kRequestResend = 200ms;

/// An id that no scenario uses, for the garbage fault's DragRequest.
constexpr const char* kGarbageId = "garbage-not-in-scenario";

std::string tick_text(std::uint64_t tick) { return "tick " + std::to_string(tick); }

dds::AircraftInfo aircraft_info(const std::string& id, dds::AircraftRole role, const std::string& leader_id,
                                const aero::AircraftParams& a) {
  return {id, role, leader_id, a.span_m, a.area_m2, a.speed_mps, a.alpha_rad, a.lift_coefficient, a.oswald};
}

/// The leader's velocity at t_s by a one-tick difference of its path (a Pose carries a velocity).
Eigen::Vector3d path_velocity_mps(const flight::LeaderPath& path, double t_s, double dt_s) {
  return (path.pose_at(t_s + dt_s).position_m - path.pose_at(t_s).position_m) / dt_s;
}

/// The clock's Tick samples as one aircraft takes them: which ticks may be computed.
class TickIntake {
 public:
  explicit TickIntake(service::ServiceRuntime& rt) : rt_(rt), reader_(rt.participant()), ticks_(rt.scenario().ticks()) {
    samples_.reserve(16);
    rt.step_on(reader_);
  }

  /// Takes what arrived; afterwards ticks 0 .. released() - 1 may be computed.
  void take() {
    samples_.clear();
    reader_.take(samples_);
    for (const dds::Tick& t : samples_) {
      const auto detail = [&] { return tick_text(t.tick); };
      if (!service::finite(t)) {
        rt_.invalid().drop(Invalid::non_finite, dds::Topic::Tick, detail);
      } else if (t.final_tick != ticks_ - 1) {
        rt_.invalid().drop(Invalid::mismatch, dds::Topic::Tick, [&] {
          return "final tick " + std::to_string(t.final_tick) + ", the scenario's is " + std::to_string(ticks_ - 1);
        });
      } else if (t.tick >= ticks_) {
        rt_.invalid().drop(Invalid::future_tick, dds::Topic::Tick, detail);
      } else if (t.tick < released_) {
        rt_.invalid().drop(Invalid::past_tick, dds::Topic::Tick, detail);
      } else {
        released_ = t.tick + 1;
      }
    }
  }
  /// Number of ticks released so far.
  [[nodiscard]] std::uint64_t released() const noexcept { return released_; }

 private:
  service::ServiceRuntime& rt_;
  dds::Reader<dds::Tick> reader_;
  std::uint64_t ticks_;
  std::vector<dds::Tick> samples_;
  std::uint64_t released_ = 0;
};

/// --fault garbage: invalid samples on every topic an aircraft could write, from writers of
/// their own so the valid streams stay untouched.
class GarbageFault {
 public:
  GarbageFault(const dds::Participant& participant, const config::Scenario& sc, const std::string& own_id)
      : pose_(participant),
        request_(participant),
        sample_(participant, dds::EndpointOptions{service::follower_partition(own_id)}),
        command_(participant, dds::EndpointOptions{service::follower_partition(other_follower(sc, own_id))}) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    bad_pose_.id = own_id;
    bad_pose_.x_m = nan;
    bad_request_.follower_id = kGarbageId;
    bad_sample_.follower_id = own_id;
    bad_sample_.cost = nan;
    bad_command_.follower_id = other_follower(sc, own_id);
    bad_command_.tick = 0;  // never a command's tick: commands start at tick 1
  }

  /// The first follower that is not `own_id` (the leader's id when there is none).
  static std::string other_follower(const config::Scenario& sc, const std::string& own_id) {
    for (const config::FollowerSpec& f : sc.followers)
      if (f.id != own_id) return f.id;
    return sc.leader.id;
  }

  /// Publishes this tick's invalid samples.
  void emit(std::uint64_t tick, double t_s) {
    bad_pose_.tick = bad_request_.tick = bad_sample_.tick = tick;
    bad_pose_.t_s = bad_sample_.t_s = t_s;
    ++bad_request_.request_id;
    pose_.write(bad_pose_);
    request_.write(bad_request_);
    sample_.write(bad_sample_);
    command_.write(bad_command_);
  }

 private:
  dds::Writer<dds::Pose> pose_;
  dds::Writer<dds::DragRequest> request_;
  dds::Writer<dds::DragSample> sample_;
  dds::Writer<dds::EscCommand> command_;
  dds::Pose bad_pose_;
  dds::DragRequest bad_request_;
  dds::DragSample bad_sample_;
  dds::EscCommand bad_command_;
};

/// What the leader and a follower share: the participant, AircraftInfo, the Pose stream, the
/// ticks and the faults.
class AircraftLink {
 public:
  AircraftLink(const service::ServiceContext& ctx, const std::string& id, const dds::AircraftInfo& info,
               const Fault& fault)
      : rt_(ctx, service::uav_name(id)), info_(rt_.participant()), poses_(rt_.participant()), ticks_(rt_), fault_(fault) {
    info_.write(info);  // transient-local: late joiners get it too
    pose_.id = id;
    // Who reads our poses: the recorder, and the wake-field service when there is a follower.
    rt_.require_matched(poses_, ctx.scenario.followers.empty() ? 1 : 2);
    if (fault.garbage) garbage_ = std::make_unique<GarbageFault>(rt_.participant(), ctx.scenario, id);
  }

  [[nodiscard]] service::ServiceRuntime& runtime() noexcept { return rt_; }
  [[nodiscard]] TickIntake& ticks() noexcept { return ticks_; }
  [[nodiscard]] const TickIntake& ticks() const noexcept { return ticks_; }

  /// Injects the faults due at `tick`, then publishes the aircraft's pose at it.
  void publish_pose(std::uint64_t tick, double t_s, const aero::AircraftPose& pose, const Eigen::Vector3d& velocity_mps) {
    if (fault_.crash_at_tick && *fault_.crash_at_tick == tick) {
      std::fprintf(stderr, "%s: --fault crash-at=%llu: aborting\n", rt_.who().c_str(),
                   static_cast<unsigned long long>(tick));
      std::abort();
    }
    if (garbage_) garbage_->emit(tick, t_s);
    pose_.tick = tick;
    pose_.t_s = t_s;
    pose_.x_m = pose.position_m.x();
    pose_.y_m = pose.position_m.y();
    pose_.z_m = pose.position_m.z();
    pose_.yaw_rad = pose.yaw_rad;
    pose_.vx_mps = velocity_mps.x();
    pose_.vy_mps = velocity_mps.y();
    pose_.vz_mps = velocity_mps.z();
    poses_.write(pose_);
  }

 private:
  service::ServiceRuntime rt_;
  dds::Writer<dds::AircraftInfo> info_;
  dds::Writer<dds::Pose> poses_;
  TickIntake ticks_;
  Fault fault_;
  std::unique_ptr<GarbageFault> garbage_;
  dds::Pose pose_;
};

/// The leader: flies its path, one Pose per released tick.
class LeaderNode {
 public:
  LeaderNode(const service::ServiceContext& ctx, const Fault& fault)
      : sc_(ctx.scenario),
        path_(sim::make_leader_path(sc_.leader)),
        link_(ctx, sc_.leader.id, aircraft_info(sc_.leader.id, dds::AircraftRole::leader, "", sc_.leader.aircraft),
              fault) {}

  /// Publishes Pose(k) for every released tick k until the run stops; returns the exit code.
  int run() {
    service::ServiceRuntime& rt = link_.runtime();
    if (!rt.announce_ready()) return rt.exit_code();
    rt.run([this, &rt] {
      link_.ticks().take();
      for (; next_ < link_.ticks().released(); ++next_) {
        const double t = static_cast<double>(next_) * sc_.dt_s;  // as run_scenario computes it
        link_.publish_pose(next_, t, path_->pose_at(t), path_velocity_mps(*path_, t, sc_.dt_s));
      }
      rt.progress().set(next_);  // not in the clock's barrier: carried by the repeats only
      return true;
    });
    return rt.exit_code();
  }

 private:
  const config::Scenario& sc_;
  std::unique_ptr<flight::LeaderPath> path_;
  AircraftLink link_;
  std::uint64_t next_ = 0;
};

/// A follower: steps with its ESC's command, asks the wake field for its drag, measures it.
class FollowerNode {
 public:
  FollowerNode(const service::ServiceContext& ctx, std::size_t follower, const Fault& fault)
      : sc_(ctx.scenario),
        spec_(sc_.followers[follower]),
        follower_(static_cast<int>(follower)),
        index_(sc_),
        wall_(sc_.clock == config::ClockMode::Wall),
        path_(sim::make_leader_path(sc_.leader)),
        aircraft_(sim::make_follower(sc_, spec_, *path_)),
        link_(ctx, spec_.id, aircraft_info(spec_.id, dds::AircraftRole::follower, sc_.leader.id, spec_.aircraft), fault),
        requests_(link_.runtime().participant()),
        samples_(link_.runtime().participant(), dds::EndpointOptions{service::follower_partition(spec_.id)}),
        commands_(link_.runtime().participant(), dds::EndpointOptions{service::follower_partition(spec_.id)}),
        replies_(link_.runtime().participant(), dds::EndpointOptions{dds::reply_partition(spec_.id)}),
        latest_command_m_(spec_.start_m.y(), spec_.start_m.z()) {
    service::ServiceRuntime& rt = link_.runtime();
    rt.require_matched(samples_, 2);   // its ESC and the recorder
    rt.require_matched(requests_, 1);  // a wake-field shard (the resend covers which one)
    rt.step_on(commands_);
    rt.step_on(replies_);
    request_.follower_id = spec_.id;
    sample_.follower_id = spec_.id;
    command_samples_.reserve(16);
    reply_samples_.reserve(16);
  }

  /// Computes every released tick as soon as its command is there, until the run stops.
  int run() {
    service::ServiceRuntime& rt = link_.runtime();
    if (!rt.announce_ready()) return rt.exit_code();
    rt.run([this] { return step(); }, [this] { return deadline(); });
    if (late_ticks_ > 0)
      std::fprintf(stderr, "%s: %llu ticks without a drag reply in time or skipped to catch up (no sample)\n", rt.who().c_str(),
                   static_cast<unsigned long long>(late_ticks_));
    return rt.exit_code();
  }

 private:
  /// Takes what arrived and computes every tick it can.
  bool step() {
    link_.ticks().take();
    take_commands();
    take_replies();
    const auto now = SteadyClock::now();
    if (awaiting_reply_) on_reply_timer(now);
    // Wall clock: more than one tick behind, fly through the missed ones and ask only at the newest.
    if (wall_ && !awaiting_reply_)
      while (next_ + 1 < link_.ticks().released()) skip_tick(next_);
    while (!awaiting_reply_ && can_begin(next_)) begin_tick(next_, now);
    return true;
  }

  SteadyClock::time_point deadline() const {
    if (!awaiting_reply_) return SteadyClock::time_point::max();
    return wall_ ? reply_deadline_ : resend_at_;
  }

  bool can_begin(std::uint64_t k) const {
    if (k >= link_.ticks().released()) return false;
    return k == 0 || wall_ || command_for_next_;  // lockstep: EscCommand(k) is needed for k >= 1
  }

  void take_commands() {
    command_samples_.clear();
    commands_.take(command_samples_);
    for (const dds::EscCommand& c : command_samples_) {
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
      } else if (wall_) {
        latest_command_m_ = {c.rel_y_m, c.rel_z_m};  // hold-last: the newest command wins
        latest_command_tick_ = c.tick;
      } else {
        command_for_next_ = true;
        latest_command_m_ = {c.rel_y_m, c.rel_z_m};
      }
    }
  }

  void take_replies() {
    reply_samples_.clear();
    replies_.take(reply_samples_);
    for (const dds::DragReply& r : reply_samples_) {
      const auto detail = [&] { return r.follower_id + " request " + std::to_string(r.request_id); };
      service::InvalidData& invalid = link_.runtime().invalid();
      if (r.follower_id != spec_.id) {
        invalid.drop(Invalid::unsolicited, dds::Topic::DragReply, detail);
      } else if (!service::finite(r)) {
        invalid.drop(Invalid::non_finite, dds::Topic::DragReply, detail);
      } else if (awaiting_reply_ && r.request_id == request_.request_id) {
        if (r.tick != request_.tick) {
          invalid.drop(Invalid::mismatch, dds::Topic::DragReply, detail);
        } else if (r.status != dds::drag_status::ok && r.status != dds::drag_status::no_aircraft_ahead) {
          invalid.drop(Invalid::refused, dds::Topic::DragReply, detail);
        } else {
          finish_tick(r);
        }
      } else if (r.request_id >= 1 && r.request_id < next_request_id_) {
        // One we sent: in lockstep an answer to a resend (already used); in wall-clock runs one
        // that came after we gave up on it.
        if (wall_) invalid.drop(Invalid::late, dds::Topic::DragReply, detail);
      } else {
        invalid.drop(Invalid::unsolicited, dds::Topic::DragReply, detail);
      }
    }
  }

  void on_reply_timer(SteadyClock::time_point now) {
    if (wall_) {
      if (now < reply_deadline_) return;
      // Too late for this tick: no sample, so the ESC issues no command and we hold the last one.
      ++late_ticks_;
      awaiting_reply_ = false;
      link_.runtime().progress().set(current_ + 1);
    } else if (now >= resend_at_) {
      requests_.write(request_);
      resend_at_ = now + kRequestResend;
    }
  }

  /// Wall clock, behind: tick k without a drag request (no sample; we hold the last command).
  void skip_tick(std::uint64_t k) {
    fly_to(k);
    current_ = k;
    next_ = k + 1;
    ++late_ticks_;
    link_.runtime().progress().set(k + 1);
  }

  /// Tick k: fly there, publish the pose, ask for the drag.
  void begin_tick(std::uint64_t k, SteadyClock::time_point now) {
    const aero::AircraftPose pose = fly_to(k);
    request_.tick = k;
    request_.request_id = next_request_id_++;
    request_.x_m = pose.position_m.x();
    request_.y_m = pose.position_m.y();
    request_.z_m = pose.position_m.z();
    request_.yaw_rad = pose.yaw_rad;
    requests_.write(request_);
    awaiting_reply_ = true;
    current_ = k;
    next_ = k + 1;
    resend_at_ = now + kRequestResend;
    reply_deadline_ = now + std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(sc_.dt_s / 2));
  }

  /// Steps the aircraft to tick k with the command it holds and publishes Pose(k); returns the pose.
  aero::AircraftPose fly_to(std::uint64_t k) {
    const double dt = sc_.dt_s;
    // The same expressions as run_scenario: the step to tick k ends at t_{k-1} + dt.
    if (k >= 1) aircraft_->step(latest_command_m_, static_cast<double>(k - 1) * dt + dt, dt);
    command_for_next_ = false;
    const double t = static_cast<double>(k) * dt;
    const aero::AircraftPose pose = aircraft_->pose();
    const Eigen::Vector3d velocity =
        k == 0 ? path_velocity_mps(*path_, t, dt) : Eigen::Vector3d((pose.position_m - last_position_m_) / dt);
    last_position_m_ = pose.position_m;
    link_.publish_pose(k, t, pose, velocity);
    relative_m_ = aircraft_->relative_position(t);
    return pose;
  }

  void finish_tick(const dds::DragReply& reply) {
    sample_.tick = current_;
    sample_.t_s = static_cast<double>(current_) * sc_.dt_s;
    sample_.rel_x_m = relative_m_.x();
    sample_.rel_y_m = relative_m_.y();
    sample_.rel_z_m = relative_m_.z();
    sample_.cost = aircraft_->measure(reply.delta_cd);  // this follower's noise stream, tick by tick
    sample_.delta_cd_true = reply.delta_cd;
    sample_.delta_cl = reply.delta_cl;
    samples_.write(sample_);
    awaiting_reply_ = false;
    link_.runtime().progress().set(current_ + 1);
  }

  const config::Scenario& sc_;
  const config::FollowerSpec& spec_;
  int follower_;
  service::AircraftIndex index_;
  bool wall_;
  std::unique_ptr<flight::LeaderPath> path_;
  std::unique_ptr<flight::Follower> aircraft_;
  AircraftLink link_;
  dds::Writer<dds::DragRequest> requests_;
  dds::Writer<dds::DragSample> samples_;
  dds::Reader<dds::EscCommand> commands_;
  dds::Reader<dds::DragReply> replies_;
  std::vector<dds::EscCommand> command_samples_;
  std::vector<dds::DragReply> reply_samples_;

  std::uint64_t next_ = 0;     ///< the next tick to begin
  std::uint64_t current_ = 0;  ///< the tick begun last
  bool awaiting_reply_ = false;
  bool command_for_next_ = false;        ///< lockstep: EscCommand(next_) is held in latest_command_m_
  Eigen::Vector2d latest_command_m_;     ///< (y, z) to fly to; the start offset before the first command
  std::uint64_t latest_command_tick_ = 0;
  std::uint64_t next_request_id_ = 1;
  dds::DragRequest request_;  ///< the outstanding request (resent as is)
  dds::DragSample sample_;
  Eigen::Vector3d relative_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_position_m_ = Eigen::Vector3d::Zero();
  SteadyClock::time_point resend_at_{};
  SteadyClock::time_point reply_deadline_{};
  std::uint64_t late_ticks_ = 0;
};

}  // namespace

Fault parse_fault(const std::string& text) {
  Fault fault;
  if (text.empty()) return fault;
  if (text == "garbage") {
    fault.garbage = true;
    return fault;
  }
  constexpr std::string_view kCrash = "crash-at=";
  if (text.rfind(kCrash, 0) == 0) {
    const std::string number = text.substr(kCrash.size());
    try {
      fault.crash_at_tick = params::parse_uint(number);
      return fault;
    } catch (const std::invalid_argument&) {
    }
    throw service::UsageError("--fault " + text + ": TICK must be a tick number");
  }
  throw service::UsageError("--fault " + text + ": unknown fault (valid: garbage, crash-at=TICK)");
}

int run_uav(const service::ServiceContext& ctx, const std::string& id, const Fault& fault) {
  const service::AircraftIndex index(ctx.scenario);
  const int member = index.find(id);
  if (member < 0) throw service::UsageError("--id " + id + ": no such aircraft in " + ctx.scenario_path);
  if (member == 0) return LeaderNode(ctx, fault).run();
  return FollowerNode(ctx, static_cast<std::size_t>(member - 1), fault).run();
}

}  // namespace upwash::uav
