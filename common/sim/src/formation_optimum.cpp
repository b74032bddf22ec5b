#include "upwash/sim/formation_optimum.hpp"

#include <stdexcept>

namespace upwash::sim {

std::vector<aero::AircraftPose> formation_poses(const config::Scenario& sc,
                                                const std::vector<aero::AircraftPose>& leader_poses,
                                                const FollowerOffsets& offsets_m) {
  std::vector<aero::AircraftPose> poses(sc.members());
  std::vector<bool> placed(sc.members(), false);
  for (std::size_t m = 0; m < sc.leaders.size(); ++m) {
    poses[m] = leader_poses.at(m);
    placed[m] = true;
  }
  // A follower is placed once the aircraft it follows is; chains end at leaders (load_scenario
  // refuses cycles), so each sweep places at least one more.
  for (std::size_t left = sc.followers.size(); left > 0;) {
    for (std::size_t i = 0; i < sc.followers.size(); ++i) {
      const std::size_t me = sc.follower_member(i), ahead = sc.followed_member(i);
      if (placed[me] || !placed[ahead]) continue;
      const Eigen::Vector3d body(sc.followers[i].start_m.x(), offsets_m.at(i).x(), offsets_m.at(i).y());
      poses[me] = {aero::body_to_world(poses[ahead], sc.member_aircraft(ahead).alpha_rad, body), poses[ahead].yaw_rad};
      placed[me] = true;
      --left;
    }
  }
  return poses;
}

FormationDrag formation_drag(const aero::WakeModel& model, const config::Scenario& sc,
                             const std::vector<aero::AircraftPose>& leader_poses, const FollowerOffsets& offsets_m) {
  const std::vector<aero::AircraftPose> poses = formation_poses(sc, leader_poses, offsets_m);
  std::vector<aero::FormationMember> members;
  for (std::size_t m = 0; m < sc.members(); ++m) members.push_back({sc.member_aircraft(m), poses[m]});
  FormationDrag d;
  double own = 0.0;
  for (std::size_t i = 0; i < sc.followers.size(); ++i) {
    const double dcd = aero::formation_coefficients(model, members, members[sc.follower_member(i)]).delta_cd;
    d.delta_cd.push_back(dcd);
    d.total_delta_cd += dcd;
    own += sc.followers[i].aircraft.own_induced_drag();
  }
  d.total_saving_pct = -100.0 * d.total_delta_cd / own;
  return d;
}

FormationOptimum find_joint_optimum(const aero::WakeModel& model, const config::Scenario& sc,
                                    const std::vector<aero::AircraftPose>& leader_poses,
                                    const std::vector<FollowerOffsets>& starts) {
  if (starts.empty()) throw std::invalid_argument("find_joint_optimum: no start");
  const std::size_t n = sc.followers.size();
  const double b = sc.span_m();
  auto allowed = [&](std::size_t i, const Eigen::Vector2d& p) {
    const config::FollowerSpec& f = sc.followers[i];
    const double side = f.start_m.y() >= 0.0 ? 1.0 : -1.0;
    return side * p.x() >= 0.0 && p.x() >= f.envelope.y_min_m && p.x() <= f.envelope.y_max_m &&
           p.y() >= f.envelope.z_min_m && p.y() <= f.envelope.z_max_m;
  };
  FormationOptimum best;
  bool have_best = false;
  for (const FollowerOffsets& start : starts) {
    if (start.size() != n) throw std::invalid_argument("find_joint_optimum: a start without one offset per follower");
    FollowerOffsets cur = start;
    double f_cur = formation_drag(model, sc, leader_poses, cur).total_delta_cd;
    for (double step = 0.05 * b; step > 1e-6 * b;) {
      bool moved = false;
      for (std::size_t i = 0; i < n; ++i)
        for (int axis = 0; axis < 2; ++axis)
          for (const double sign : {1.0, -1.0}) {
            FollowerOffsets trial = cur;
            trial[i][axis] += sign * step;
            if (!allowed(i, trial[i])) continue;
            const double f = formation_drag(model, sc, leader_poses, trial).total_delta_cd;
            if (f < f_cur) {
              cur = std::move(trial);
              f_cur = f;
              moved = true;
              break;  // this coordinate moved: on to the next
            }
          }
      if (!moved) step *= 0.5;
    }
    if (!have_best || f_cur < best.drag.total_delta_cd) {
      best = {cur, formation_drag(model, sc, leader_poses, cur)};
      have_best = true;
    }
  }
  return best;
}

int follower_depth(const config::Scenario& sc, std::size_t follower) {
  int depth = 1;
  for (std::size_t m = sc.followed_member(follower); m >= sc.leaders.size();
       m = sc.followed_member(m - sc.leaders.size()))
    ++depth;
  return depth;
}

}  // namespace upwash::sim
