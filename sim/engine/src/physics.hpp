#pragma once
// The physics engine under the motion level: static shapes, one circle body per robot, the velocities
// the motion level gives them, a step, and the contacts that began in it. Two engines stand behind it:
// Debian's Box2D 2.4.1 and the vendored Box2D v3.1.1 (third_party/box2d-v3), chosen by motion.engine
// (docs/benchmarks.md, "Box2D v3 against 2.4.1"). Both headers are <box2d/box2d.h>: each engine lives
// in a source file of its own, and only this interface meets the rest.
#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hexswarm {

struct BodyState {
  Eigen::Vector2d position;
  Eigen::Vector2d velocity;
  double heading;
  bool awake;
};

// Two shapes that began to touch in the last step: their tags (as given to add_static and add_robot)
// and where.
struct Touch {
  std::uintptr_t a, b;
  Eigen::Vector2d where;
};

class Physics {
 public:
  virtual ~Physics() = default;
  // A convex polygon, counter-clockwise, at most 8 corners.
  virtual void add_static(const std::vector<Eigen::Vector2d>& corners, std::uintptr_t tag) = 0;
  // Body ids count from 0 in the order robots are added.
  virtual void add_robot(const Eigen::Vector2d& at, double heading, double radius, std::uintptr_t tag) = 0;
  // Called for one body at a time (never from two threads at once).
  virtual void set_velocity(int body, const Eigen::Vector2d& linear, double angular) = 0;
  // The body stops dead and becomes part of the scenery.
  virtual void freeze(int body) = 0;
  virtual void step(double dt) = 0;
  // Safe to call for distinct bodies from several threads between steps.
  virtual BodyState state(int body) const = 0;
  // The contacts that began in the last step; the caller clears them.
  virtual std::vector<Touch>& touches() = 0;
};

// One of physics_engines() (motion_world.hpp); empty: the first.
std::unique_ptr<Physics> make_physics(const std::string& engine);

std::unique_ptr<Physics> make_box2d_v2();
std::unique_ptr<Physics> make_box2d_v3();

}  // namespace hexswarm
