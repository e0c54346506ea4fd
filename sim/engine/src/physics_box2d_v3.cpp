// The motion level's bodies in Box2D v3.1.1 (physics.hpp), vendored in third_party/box2d-v3. Its C
// headers are read inside a namespace of their own: their types are named as 2.4.1's (b2Vec2, ...),
// which the rest of the program holds, and the functions keep their C names.
#include <assert.h>
#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "physics.hpp"

namespace hexswarm::v3 {
#include <box2d/box2d.h>
}  // namespace hexswarm::v3

namespace hexswarm {
namespace {

using namespace v3;

b2Vec2 to_b2(const Eigen::Vector2d& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }
Eigen::Vector2d from_b2(const b2Vec2& v) { return {v.x, v.y}; }
void* as_data(std::uintptr_t tag) { return reinterpret_cast<void*>(tag); }
std::uintptr_t as_tag(void* data) { return reinterpret_cast<std::uintptr_t>(data); }

// As 2.4.1 is used: no gravity, no continuous collision, circles of density 1 without friction; v3
// solves with its default 4 sub-steps, on the calling thread (the motion level's threads sense and
// steer), which v3 keeps deterministic.
class Box2dV3 final : public Physics {
 public:
  Box2dV3() {
    b2WorldDef wd = b2DefaultWorldDef();
    wd.gravity = b2Vec2{0, 0};
    wd.enableContinuous = false;
    world_ = b2CreateWorld(&wd);
    b2BodyDef gd = b2DefaultBodyDef();
    ground_ = b2CreateBody(world_, &gd);
  }
  ~Box2dV3() override { b2DestroyWorld(world_); }
  Box2dV3(const Box2dV3&) = delete;
  Box2dV3& operator=(const Box2dV3&) = delete;

  void add_static(const std::vector<Eigen::Vector2d>& corners, std::uintptr_t tag) override {
    std::vector<b2Vec2> pts;
    for (const auto& c : corners) pts.push_back(to_b2(c));
    const b2Hull hull = b2ComputeHull(pts.data(), static_cast<int>(pts.size()));
    const b2Polygon polygon = b2MakePolygon(&hull, 0);
    b2ShapeDef sd = b2DefaultShapeDef();
    sd.userData = as_data(tag);
    b2CreatePolygonShape(ground_, &sd, &polygon);
  }

  void add_robot(const Eigen::Vector2d& at, double heading, double radius, std::uintptr_t tag) override {
    b2BodyDef bd = b2DefaultBodyDef();
    bd.type = b2_dynamicBody;
    bd.position = to_b2(at);
    bd.rotation = b2MakeRot(static_cast<float>(heading));
    const b2BodyId body = b2CreateBody(world_, &bd);
    b2ShapeDef sd = b2DefaultShapeDef();
    sd.density = 1;
    sd.material.friction = 0;
    sd.userData = as_data(tag);
    const b2Circle circle{{0, 0}, static_cast<float>(radius)};
    b2CreateCircleShape(body, &sd, &circle);
    bodies_.push_back(body);
  }

  void set_velocity(int body, const Eigen::Vector2d& linear, double angular) override {
    b2Body_SetLinearVelocity(bodies_[body], to_b2(linear));
    b2Body_SetAngularVelocity(bodies_[body], static_cast<float>(angular));
  }

  void freeze(int body) override {
    b2Body_SetLinearVelocity(bodies_[body], b2Vec2{0, 0});
    b2Body_SetAngularVelocity(bodies_[body], 0);
    b2Body_SetType(bodies_[body], b2_staticBody);
  }

  void step(double dt) override {
    b2World_Step(world_, static_cast<float>(dt), 4);
    const b2ContactEvents events = b2World_GetContactEvents(world_);
    for (int i = 0; i < events.beginCount; ++i) {
      const b2ContactBeginTouchEvent& e = events.beginEvents[i];
      const Eigen::Vector2d where = e.manifold.pointCount > 0 ? from_b2(e.manifold.points[0].point)
                                                               : from_b2(b2Body_GetPosition(b2Shape_GetBody(e.shapeIdA)));
      touches_.push_back({as_tag(b2Shape_GetUserData(e.shapeIdA)), as_tag(b2Shape_GetUserData(e.shapeIdB)), where});
    }
  }

  BodyState state(int body) const override {
    const b2BodyId b = bodies_[body];
    return {from_b2(b2Body_GetPosition(b)), from_b2(b2Body_GetLinearVelocity(b)), b2Rot_GetAngle(b2Body_GetRotation(b)),
            b2Body_IsAwake(b)};
  }

  std::vector<Touch>& touches() override { return touches_; }

 private:
  b2WorldId world_{};
  b2BodyId ground_{};
  std::vector<b2BodyId> bodies_;
  std::vector<Touch> touches_;
};

}  // namespace

std::unique_ptr<Physics> make_box2d_v3() { return std::make_unique<Box2dV3>(); }

}  // namespace hexswarm
