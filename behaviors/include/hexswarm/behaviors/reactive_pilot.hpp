#pragma once
// Reactive motion behaviours: waypoint following with obstacle avoidance, and a safety governor.
//
// - Steering (sampled velocity obstacles): candidate velocities around the preferred one (straight at
//   the waypoint) are scored by how far they stray from it and by how soon they would touch a sensed
//   robot (assumed to keep its velocity) or obstacle point. A small preference for the right-hand side
//   makes two robots meeting head-on pass each other on the same side instead of mirroring each other.
// - Governor: whatever the steering chose, the forward speed is capped so that the robot can still brake
//   to a stop within its share of every gap ahead: the whole gap to a static obstacle, half the gap to
//   another robot (which keeps the other half). With every robot doing this, no two ever touch.
// - StraightPilot drives at the waypoint and ignores everything: the baseline that shows what avoidance
//   does, and the way to produce a deliberate collision for `hexswarm validate`.
#include "hexswarm/api/pilot.hpp"

namespace hexswarm {

class ReactivePilot final : public Pilot {
 public:
  explicit ReactivePilot(const PilotParams& params) : p_(params) {}
  PilotOutput steer(const PilotInput& in) const override;

 private:
  PilotParams p_;
};

class StraightPilot final : public Pilot {
 public:
  explicit StraightPilot(const PilotParams& params) : p_(params) {}
  PilotOutput steer(const PilotInput& in) const override;

 private:
  PilotParams p_;
};

}  // namespace hexswarm
