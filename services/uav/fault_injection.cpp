#include "fault_injection.hpp"

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <utility>

#include "upwash/dds/dds.hpp"
#include "upwash/service/names.hpp"

namespace upwash::uav {
namespace {

/// An id that no scenario uses, for the garbage fault's DragRequest.
constexpr const char* kGarbageId = "garbage-not-in-scenario";

/// The first follower that is not `own_id` (the leader's id when there is none).
std::string other_follower(const config::Scenario& sc, const std::string& own_id) {
  for (const config::FollowerSpec& f : sc.followers)
    if (f.id != own_id) return f.id;
  return sc.leaders.front().id;
}

}  // namespace

/// --fault garbage: invalid samples on every topic an aircraft could write.
class GarbageWriters {
 public:
  GarbageWriters(const dds::Participant& participant, const config::Scenario& sc, const std::string& own_id)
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

FaultInjector::FaultInjector(const dds::Participant& participant, const config::Scenario& sc, const std::string& own_id,
                             const Fault& fault, std::string who)
    : fault_(fault), who_(std::move(who)) {
  if (fault.garbage) garbage_ = std::make_unique<GarbageWriters>(participant, sc, own_id);
}

FaultInjector::~FaultInjector() = default;

bool FaultInjector::before_pose(std::uint64_t tick, double t_s) {
  if (fault_.crash_at_tick && *fault_.crash_at_tick == tick) {
    std::fprintf(stderr, "%s: --fault crash-at=%llu: aborting\n", who_.c_str(), static_cast<unsigned long long>(tick));
    std::abort();
  }
  if (garbage_) garbage_->emit(tick, t_s);
  if (fault_.stall_at_tick && tick >= *fault_.stall_at_tick) {
    if (tick == *fault_.stall_at_tick)
      std::fprintf(stderr, "%s: --fault stall-at=%llu: publishing no more poses\n", who_.c_str(),
                   static_cast<unsigned long long>(tick));
    return false;
  }
  return true;
}

}  // namespace upwash::uav
