// The motion level's bodies in Debian's Box2D 2.4.1 (physics.hpp).
#include <box2d/box2d.h>

#include <stdexcept>

#include "hexswarm/engine/motion_world.hpp"
#include "physics.hpp"

namespace hexswarm {
namespace {

b2Vec2 to_b2(const Eigen::Vector2d& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }
Eigen::Vector2d from_b2(const b2Vec2& v) { return {v.x, v.y}; }

// Contacts are buffered while Box2D steps (nothing may change the world inside its callbacks).
class ContactBuffer final : public b2ContactListener {
 public:
  void BeginContact(b2Contact* contact) override {
    b2WorldManifold wm;
    contact->GetWorldManifold(&wm);
    begun.push_back({contact->GetFixtureA()->GetUserData().pointer, contact->GetFixtureB()->GetUserData().pointer,
                     from_b2(wm.points[0])});
  }
  std::vector<Touch> begun;
};

class Box2dV2 final : public Physics {
 public:
  Box2dV2() {
    world_.SetContactListener(&contacts_);
    // No continuous collision: a robot moves a few centimetres per step, far less than its radius, so it
    // cannot tunnel through anything, and time-of-impact sub-stepping would cost every step.
    world_.SetContinuousPhysics(false);
    b2BodyDef ground;
    ground_ = world_.CreateBody(&ground);
  }

  void add_static(const std::vector<Eigen::Vector2d>& corners, std::uintptr_t tag) override {
    std::vector<b2Vec2> pts;
    for (const auto& c : corners) pts.push_back(to_b2(c));
    b2PolygonShape shape;
    shape.Set(pts.data(), static_cast<int32>(pts.size()));
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.userData.pointer = tag;
    ground_->CreateFixture(&fd);
  }

  void add_robot(const Eigen::Vector2d& at, double heading, double radius, std::uintptr_t tag) override {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position = to_b2(at);
    bd.angle = static_cast<float>(heading);
    b2Body* body = world_.CreateBody(&bd);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(radius);
    b2FixtureDef fd;
    fd.shape = &circle;
    fd.density = 1;
    fd.friction = 0;
    fd.userData.pointer = tag;
    body->CreateFixture(&fd);
    bodies_.push_back(body);
  }

  void set_velocity(int body, const Eigen::Vector2d& linear, double angular) override {
    bodies_[body]->SetLinearVelocity(to_b2(linear));
    bodies_[body]->SetAngularVelocity(static_cast<float>(angular));
  }

  void freeze(int body) override {
    bodies_[body]->SetLinearVelocity(b2Vec2(0, 0));
    bodies_[body]->SetAngularVelocity(0);
    bodies_[body]->SetType(b2_staticBody);
  }

  void step(double dt) override { world_.Step(static_cast<float>(dt), 8, 3); }

  BodyState state(int body) const override {
    const b2Body* b = bodies_[body];
    return {from_b2(b->GetPosition()), from_b2(b->GetLinearVelocity()), b->GetAngle(), b->IsAwake()};
  }

  std::vector<Touch>& touches() override { return contacts_.begun; }

 private:
  b2World world_{b2Vec2(0, 0)};
  b2Body* ground_ = nullptr;
  std::vector<b2Body*> bodies_;
  ContactBuffer contacts_;
};

}  // namespace

std::unique_ptr<Physics> make_box2d_v2() { return std::make_unique<Box2dV2>(); }

const std::vector<std::string>& physics_engines() {
  static const std::vector<std::string> names = {"box2d_v2", "box2d_v3"};
  return names;
}

std::unique_ptr<Physics> make_physics(const std::string& engine) {
  if (engine.empty() || engine == physics_engines()[0]) return make_box2d_v2();
  if (engine == physics_engines()[1]) return make_box2d_v3();
  throw std::invalid_argument("no physics engine named " + engine);
}

}  // namespace hexswarm
