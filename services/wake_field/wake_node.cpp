#include "wake_node.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <vector>

#include "upwash/aero/formation_wake.hpp"
#include "upwash/dds/dds.hpp"
#include "upwash/flight/follower.hpp"
#include "upwash/service/checks.hpp"
#include "upwash/service/journal.hpp"
#include "upwash/service/names.hpp"
#include "upwash/service/runtime.hpp"
#include "upwash/service/wire_adapter.hpp"

namespace upwash::wake {
namespace {

using service::Invalid;

/// Ticks of poses held per aircraft: the Pose topic's depth. The clock's window keeps every
/// aircraft within a few ticks of the slowest follower, far inside this.
constexpr std::uint64_t kPoseRing = dds::kPerTickHistoryDepth;
constexpr std::uint64_t kNoTick = std::numeric_limits<std::uint64_t>::max();
/// Wall clock: an aircraft that is this much short of formation_coefficients' streamwise gap
/// (kMinStreamwiseGap_m) from being ahead of the asker contributes nothing whatever its exact
/// pose, so the answer need not wait for its Pose(k): formation members hold their along-track
/// offsets, which change by millimetres per tick (side by side followers are 1 m short).
constexpr double kNotAheadMargin_m = 0.5;

/// A journal record: an answer given (its follower by its index among the served ones). A
/// restart takes up each follower at the tick after its last answer and answers a repeat of the
/// last request with the same numbers.
struct AnswerRecord {
  std::uint64_t served;
  std::uint64_t tick;
  std::uint64_t request_id;
  double delta_cl, delta_cd;
  std::int32_t status;
};

/// One shard: answers the DragRequests of its followers once it holds Pose(k) of every aircraft.
class WakeNode {
 public:
  WakeNode(const service::ServiceContext& ctx, int shard, int shards)
      : sc_(ctx.scenario),
        index_(sc_),
        model_(sc_.wake),
        wall_(sc_.clock == config::ClockMode::Wall),
        rt_(ctx, service::wake_name(shard)),
        infos_(rt_.participant()),
        served_of_follower_(sc_.followers.size(), -1),
        ring_(kPoseRing * index_.size()),
        newest_(index_.size()),
        journal_(ctx, rt_.name()) {
    // Members in run_scenario's order, [leaders..., followers...]: formation_coefficients sums the
    // wakes in this order, so the same order gives the same bits.
    for (std::size_t m = 0; m < sc_.members(); ++m) members_.push_back({sc_.member_aircraft(m), {}});

    served_.reserve(sc_.followers.size());
    for (std::size_t j = 0; j < sc_.followers.size(); ++j) {
      if (service::shard_of(j, shards) != shard) continue;
      served_of_follower_[j] = static_cast<int>(served_.size());
      served_.emplace_back(rt_.participant(), sc_.followers[j].id, sc_.follower_member(j));
      served_.back().reply.shard = shard;
      rt_.require_matched(served_.back().writer, 2);  // the follower and the recorder
    }
    rt_.step_on(infos_);
    if (served_.empty()) {
      std::fprintf(stderr, "%s: no follower is served by shard %d of %d; idle\n", rt_.who().c_str(), shard, shards);
      return;
    }
    poses_.emplace(rt_.participant(), dds::EndpointOptions{std::string(service::kAllAircraftPartitions)});
    requests_.emplace(rt_.participant());
    rt_.step_on(*poses_);
    rt_.step_on(*requests_);
    rt_.require_matched(*poses_, static_cast<int>(index_.size()));
    rt_.require_matched(*requests_, static_cast<int>(sc_.followers.size()));
    rt_.progress().describe_wait([this] { return wait_reason(); });
    for (const AnswerRecord& a : journal_.replay()) {
      Served& sv = served_.at(a.served);
      sv.recent[a.tick % sv.recent.size()] = a;
      sv.next_tick = a.tick + 1;
      sv.reply.tick = a.tick;
      sv.reply.request_id = a.request_id;
      sv.reply.delta_cl = a.delta_cl;
      sv.reply.delta_cd = a.delta_cd;
      sv.reply.status = a.status;
    }
    journal_.release_replay();
    rt_.progress().set(lowest_open_tick());
  }

  /// Answers requests until the run stops.
  int run() {
    if (!rt_.announce_ready()) return rt_.exit_code();
    // Resumed: our history died with us, so a reader that died with us too (the recorder) would
    // never get the recent replies: published again (the readers keep the first of each tick);
    // and again whenever the run waits (ServiceRuntime::repeat_while_waiting).
    publish_recent();
    rt_.repeat_while_waiting([this] { publish_recent(); });
    rt_.run([this] {
      take_infos();
      if (served_.empty()) return true;
      poses_->take_each([this](const dds::Pose& p) { on_pose(p); });
      requests_->take_each([this](const dds::DragRequest& r) { on_request(r); });
      for (Served& s : served_)
        if (s.pending) try_answer(s);
      rt_.progress().set(lowest_open_tick());  // not in the clock's barrier: carried by the repeats
      return true;
    });
    if (wall_)
      std::fprintf(stderr, "%s: %llu answers, %llu of them with another aircraft dead-reckoned from an older Pose\n",
                   rt_.who().c_str(), static_cast<unsigned long long>(answers_),
                   static_cast<unsigned long long>(predicted_));
    return rt_.exit_code();
  }

 private:
  struct Served {
    Served(const dds::Participant& participant, const std::string& id, std::size_t member_index)
        : member(member_index), writer(participant, dds::EndpointOptions{dds::reply_partition(id)}) {
      reply.follower_id = id;
    }
    std::size_t member;                  ///< index in members_
    dds::Writer<dds::DragReply> writer;  ///< in the follower's reply partition
    std::uint64_t next_tick = 0;         ///< lowest tick not answered yet
    std::array<AnswerRecord, dds::kTickHistoryDepth> recent{};  ///< the last answers, by tick
    bool pending = false;                ///< `request` waits for poses
    dds::DragRequest request;
    dds::DragReply reply;  ///< the last answer, for repeated requests
  };
  struct PoseSlot {
    std::uint64_t tick = kNoTick;
    aero::AircraftPose pose;
    Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();  ///< for dead reckoning (wall clock)
  };

  /// The last kTickHistoryDepth answers to each follower, again.
  void publish_recent() {
    for (Served& sv : served_)
      for (std::uint64_t k = sv.next_tick - std::min<std::uint64_t>(sv.next_tick, sv.recent.size()); k < sv.next_tick;
           ++k) {
        const AnswerRecord& a = sv.recent[k % sv.recent.size()];
        if (a.tick != k || a.request_id == 0) continue;  // wall clock: a tick not asked about
        dds::DragReply r = sv.reply;
        r.tick = a.tick;
        r.request_id = a.request_id;
        r.delta_cl = a.delta_cl;
        r.delta_cd = a.delta_cd;
        r.status = a.status;
        sv.writer.write(r);
      }
  }

  /// What the lowest open request waits for, in words, for a stalled run's report.
  std::string wait_reason() {
    for (Served& s : served_) {
      if (s.next_tick >= sc_.ticks()) continue;
      const std::string tick = "tick " + std::to_string(s.pending ? s.request.tick : s.next_tick);
      if (!s.pending) return "DragRequest(" + s.reply.follower_id + ", " + tick + ")";
      for (std::size_t m = 0; m < members_.size(); ++m)
        if (slot(s.request.tick, m).tick != s.request.tick)
          return "Pose(" + index_.id(m) + ", " + tick + ") for " + s.reply.follower_id + "'s request";
    }
    return "";
  }

  std::uint64_t lowest_open_tick() const {
    std::uint64_t low = kNoTick;
    for (const Served& s : served_) low = std::min(low, s.next_tick);
    return low;
  }
  PoseSlot& slot(std::uint64_t tick, std::size_t member) { return ring_[(tick % kPoseRing) * index_.size() + member]; }

  /// True when `other` is so far from being ahead of `asker` (along other's heading) that
  /// formation_coefficients leaves it out even after it has moved for a while.
  static bool clearly_not_ahead(const aero::AircraftPose& other, const aero::AircraftPose& asker) {
    const Eigen::Vector3d d = asker.position_m - other.position_m;
    const double behind_m = -(std::cos(other.yaw_rad) * d.x() + std::sin(other.yaw_rad) * d.y());
    return behind_m < aero::kMinStreamwiseGap_m - kNotAheadMargin_m;
  }

  void take_infos() {
    infos_.take_each([this](const dds::AircraftInfo& a) {
      const int m = index_.find(a.id);
      const auto detail = [&] { return a.id; };
      if (m < 0) return rt_.invalid().drop(Invalid::unknown_id, dds::Topic::AircraftInfo, detail);
      dds::AircraftInfo ours = a;  // what it would say with the scenario's parameters
      service::to_message(members_[static_cast<std::size_t>(m)].params, ours);
      const bool same = a == ours && (a.role == dds::AircraftRole::leader) == (m < static_cast<int>(index_.leaders()));
      // We compute with the scenario's parameters; an aircraft describing itself otherwise runs
      // another scenario file, which would make the answers wrong for it.
      if (!same) rt_.invalid().drop(Invalid::mismatch, dds::Topic::AircraftInfo, detail);
    });
  }

  void on_pose(const dds::Pose& p) {
    const int m = index_.find(p.id);
    const auto detail = [&] { return p.id + " tick " + std::to_string(p.tick); };
    if (m < 0) return rt_.invalid().drop(Invalid::unknown_id, dds::Topic::Pose, detail);
    if (!service::finite(p)) return rt_.invalid().drop(Invalid::non_finite, dds::Topic::Pose, detail);
    if (p.tick >= sc_.ticks()) return rt_.invalid().drop(Invalid::future_tick, dds::Topic::Pose, detail);
    const std::uint64_t low = lowest_open_tick();
    PoseSlot& s = slot(p.tick, static_cast<std::size_t>(m));
    PoseSlot& newest = newest_[static_cast<std::size_t>(m)];
    if (newest.tick == kNoTick || p.tick > newest.tick)
      newest = {p.tick, service::from_message(p), service::velocity_from_message(p)};
    if (wall_) {
      // Wall clock: followers skip ticks when behind, and a follower's request may come before or
      // after the poses of its tick, so the ring follows each aircraft's newest pose (not the
      // lowest open tick: a follower that fell behind must not push everyone's poses out).
      if (p.tick + kPoseRing <= newest.tick || (s.tick != kNoTick && s.tick >= p.tick)) return;
    } else {
      if (p.tick < low) return rt_.invalid().drop(Invalid::past_tick, dds::Topic::Pose, detail);
      if (p.tick >= low + kPoseRing) return rt_.invalid().drop(Invalid::future_tick, dds::Topic::Pose, detail);
      if (s.tick == p.tick)
        return rt_.invalid().drop(Invalid::past_tick, dds::Topic::Pose, detail);  // a second Pose(k)
    }
    s.tick = p.tick;
    s.pose = service::from_message(p);
  }

  /// Wall clock: aircraft m's pose at tick k when Pose(k) is not here (yet): dead-reckoned from its
  /// newest Pose of a tick before k, at most recovery.max_age_s old (then `predicted` is set); else,
  /// if it is clearly not ahead of the asker, its newest pose (left out of the sum either way).
  std::optional<aero::AircraftPose> wall_pose(std::size_t m, std::uint64_t k, const aero::AircraftPose& asker,
                                              bool& predicted) const {
    const PoseSlot& newest = newest_[m];
    if (newest.tick == kNoTick) return std::nullopt;
    if (newest.tick < k && static_cast<double>(k - newest.tick) * sc_.dt_s <= sc_.recovery.max_age_s) {
      predicted = true;
      return flight::predict_pose({newest.pose, newest.velocity_mps}, newest.tick, k, sc_.dt_s);
    }
    if (clearly_not_ahead(newest.pose, asker)) return newest.pose;
    return std::nullopt;
  }

  void on_request(const dds::DragRequest& r) {
    const int f = index_.find_follower(r.follower_id);
    const auto detail = [&] { return r.follower_id + " tick " + std::to_string(r.tick); };
    if (f < 0) return rt_.invalid().drop(Invalid::unknown_id, dds::Topic::DragRequest, detail);
    const int s = served_of_follower_[static_cast<std::size_t>(f)];
    if (s < 0) return;  // another shard's follower
    if (!service::finite(r)) return rt_.invalid().drop(Invalid::non_finite, dds::Topic::DragRequest, detail);
    Served& sv = served_[static_cast<std::size_t>(s)];
    if (sv.next_tick > 0 && r.tick == sv.next_tick - 1) {
      // A repeated request (its reply was lost or slow): answered again, same numbers.
      sv.reply.request_id = r.request_id;
      sv.writer.write(sv.reply);
      return;
    }
    if (r.tick < sv.next_tick) return rt_.invalid().drop(Invalid::past_tick, dds::Topic::DragRequest, detail);
    if (r.tick >= sc_.ticks()) return rt_.invalid().drop(Invalid::future_tick, dds::Topic::DragRequest, detail);
    if (r.tick >= sv.next_tick + kPoseRing) {
      // Wall clock: the follower went on without us (we were down): take it up where it is.
      // Lockstep never gets this far ahead.
      if (!wall_) return rt_.invalid().drop(Invalid::future_tick, dds::Topic::DragRequest, detail);
      sv.next_tick = r.tick;
    }
    sv.request = r;  // a newer request supersedes one still waiting
    sv.pending = true;
  }

  void try_answer(Served& sv) {
    const std::uint64_t k = sv.request.tick;
    const aero::AircraftPose asker = service::from_message(sv.request);
    bool predicted = false;
    for (std::size_t m = 0; m < members_.size(); ++m) {
      if (m == sv.member) continue;  // at the pose it asks about (its Pose(k) says the same)
      // Pose(k) of every aircraft: an answer from an older pose of an aircraft ahead as it is (the
      // leader 15 cm back at 1 kHz) puts noise into the cost that the ESC's gradient estimate
      // cannot tell from its dither (measured: it stops converging). In wall-clock runs, where a
      // link's delay may hold Pose(k) back, it is dead-reckoned instead (wall_pose): along its
      // velocity the position is off by half the acceleration times the age squared (the
      // meandering leader: under 0.1 mm at 25 ms), not 15 cm per tick.
      if (slot(k, m).tick == k) {
        members_[m].pose = slot(k, m).pose;
      } else if (const auto pose = wall_ ? wall_pose(m, k, asker, predicted) : std::nullopt) {
        members_[m].pose = *pose;
      } else {
        return;
      }
    }
    if (!wall_ && slot(k, sv.member).tick != k) return;  // wall clock: a late Pose(k) of the asker is not needed
    members_[sv.member].pose = asker;
    const aero::InducedCoefficients c = aero::formation_coefficients(model_, members_, members_[sv.member]);
    sv.reply.tick = k;
    sv.reply.request_id = sv.request.request_id;
    service::to_message(c, sv.reply);
    sv.reply.status = dds::drag_status::ok;
    // Journalled before publishing: a kill in between leaves an answer that neither the follower
    // nor the recorder got, which the restart publishes again with the recent ones (the other
    // order lost one for good when the recorder died at the same moment: the follower had it and
    // asked no more).
    const AnswerRecord answer{static_cast<std::uint64_t>(&sv - served_.data()), k, sv.reply.request_id,
                              sv.reply.delta_cl, sv.reply.delta_cd, sv.reply.status};
    journal_.append(answer);
    sv.recent[k % sv.recent.size()] = answer;
    sv.writer.write(sv.reply);
    sv.next_tick = k + 1;
    sv.pending = false;
    ++answers_;
    predicted_ += predicted ? 1 : 0;
  }

  const config::Scenario& sc_;
  service::AircraftIndex index_;
  aero::WakeModel model_;
  bool wall_;
  service::ServiceRuntime rt_;
  dds::Reader<dds::AircraftInfo> infos_;
  std::optional<dds::Reader<dds::Pose>> poses_;            // none on an idle shard
  std::optional<dds::Reader<dds::DragRequest>> requests_;  // none on an idle shard
  std::vector<Served> served_;
  std::vector<int> served_of_follower_;  ///< follower index -> index in served_, or -1
  std::vector<PoseSlot> ring_;           ///< kPoseRing ticks x aircraft
  std::vector<PoseSlot> newest_;         ///< per aircraft, its newest pose (wall clock)
  std::uint64_t answers_ = 0;            ///< answers given by this process
  std::uint64_t predicted_ = 0;          ///< wall clock: of them, those with a dead-reckoned pose
  std::vector<aero::FormationMember> members_;
  service::JournalOf<AnswerRecord> journal_;
};

}  // namespace

int run_wake(const service::ServiceContext& ctx, int shard, int shards) {
  if (shards < 1) throw service::UsageError("--shards " + std::to_string(shards) + ": must be at least 1");
  if (shard < 0 || shard >= shards)
    throw service::UsageError("--shard " + std::to_string(shard) + ": must be 0.." + std::to_string(shards - 1));
  return WakeNode(ctx, shard, shards).run();
}

}  // namespace upwash::wake
