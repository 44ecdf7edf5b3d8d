#include "method/lobe_succession.h"

#include <algorithm>
#include <cmath>

#include "control/flocking.h"

namespace shoal {
namespace {

const RobotState* state_of(const std::vector<RobotState>& troop, RobotId id) {
  for (const RobotState& st : troop)
    if (st.id == id) return &st;
  return nullptr;
}

}  // namespace

Corridor corridor_against(const Scenario& s, const GroupInfo& p) {
  Corridor c = corridor_of(p, s.drive.body_radius);
  const TroopSpec* t = s.troop(p.troop);
  // An arrived troop is gone round where it stands: it has no way on.
  if (!t || t->robots.empty() || p.leader == t->robots.front() || p.mode == TroopMode::arrived)
    return c;
  const Vec2 way = p.target - p.centroid;
  if (way.norm() < 1e-9) return c;
  // The same corridor, turned onto the way: its extents measured anew.
  GroupInfo along = p;
  along.leader_pose.theta = std::atan2(way.y(), way.x());
  along.leader_twist.v = std::abs(p.leader_twist.v);
  return corridor_of(along, s.drive.body_radius);
}

bool hand_over_lost_subleaders(LocalInfo& p, const std::vector<RobotState>& troop,
                               const Scenario& s) {
  bool any = false;
  const double theta_f = std::atan2(p.forward.y(), p.forward.x());
  for (auto sp = p.subleaders.begin(); sp != p.subleaders.end();) {
    const RobotState* lost = state_of(troop, sp->robot);
    if (!lost || !lost->lost) {
      ++sp;
      continue;
    }
    // The lobe: the live robots that flock behind the lost sub-leader.
    const RobotState* next = nullptr;
    for (const Assignment& a : p.assignments) {
      if (a.role != Role::flock || a.ref != sp->robot) continue;
      const RobotState* st = state_of(troop, a.robot);
      if (!st || st->lost) continue;
      const double ahead = p.forward.dot(st->pose.position());
      if (!next || ahead > p.forward.dot(next->pose.position()) ||
          (ahead == p.forward.dot(next->pose.position()) && st->id < next->id))
        next = st;
    }
    any = true;
    if (!next) {
      sp = p.subleaders.erase(sp);
      continue;
    }
    const Vec2 moved = next->pose.position() - lost->pose.position();
    const RobotId was = sp->robot;
    sp->robot = next->id;
    sp->origin += moved;
    sp->apogee += moved;
    for (Assignment& a : p.assignments) {
      if (a.robot == next->id) {
        a.role = Role::bypass;
        a.ref = 0;
      } else if (a.role == Role::flock && a.ref == was) {
        const RobotState* st = state_of(troop, a.robot);
        if (!st || st->lost) continue;
        const Slot now = flock_slot_now(next->pose, st->pose, theta_f, s.sbc.d);
        a.ref = next->id;
        a.l_d = now.l;
        a.psi_d = now.psi;
      }
    }
    ++sp;
  }
  return any;
}

}  // namespace shoal
