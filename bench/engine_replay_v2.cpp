// A workload (engine_workload.hpp) replayed in Debian's Box2D 2.4.1, set up and stepped as the motion
// level does (sim/engine/src/motion_world.cpp): no gravity, no continuous collision, 8 velocity and 3
// position iterations, circles of density 1 and no friction, a contact listener reading each begun
// contact's manifold, and every body's position, velocity, angle and sleep read back after each step.
// Usage: engine_replay_v2 WORKLOAD [REPEATS]   Prints CSV: engine,threads,robots,steps,wall_s,ms_per_step,contacts,awake_bodies
#include <box2d/box2d.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "engine_workload.hpp"

namespace {

struct Contacts final : b2ContactListener {
  void BeginContact(b2Contact* contact) override {
    b2WorldManifold wm;
    contact->GetWorldManifold(&wm);
    ++begun;
  }
  long begun = 0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: engine_replay_v2 WORKLOAD [REPEATS]\n");
    return 2;
  }
  const hexswarm::bench::Workload w = hexswarm::bench::load(argv[1]);
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  double best = 1e30;
  long contacts = 0;
  double awake = 0;
  for (int rep = 0; rep < repeats; ++rep) {
    b2World world(b2Vec2(0, 0));
    Contacts listener;
    world.SetContactListener(&listener);
    world.SetContinuousPhysics(false);
    b2BodyDef gd;
    b2Body* ground = world.CreateBody(&gd);
    for (const auto& p : w.statics) {
      std::vector<b2Vec2> pts;
      for (std::size_t i = 0; i + 1 < p.size(); i += 2) pts.emplace_back(p[i], p[i + 1]);
      b2PolygonShape shape;
      shape.Set(pts.data(), static_cast<int32>(pts.size()));
      b2FixtureDef fd;
      fd.shape = &shape;
      ground->CreateFixture(&fd);
    }
    std::vector<b2Body*> bodies;
    for (int r = 0; r < w.robots(); ++r) {
      b2BodyDef bd;
      bd.type = b2_dynamicBody;
      bd.position.Set(w.starts[3 * r], w.starts[3 * r + 1]);
      bd.angle = w.starts[3 * r + 2];
      b2Body* b = world.CreateBody(&bd);
      b2CircleShape circle;
      circle.m_radius = w.robot_radius;
      b2FixtureDef fd;
      fd.shape = &circle;
      fd.density = 1;
      fd.friction = 0;
      b->CreateFixture(&fd);
      bodies.push_back(b);
    }
    std::vector<float> state(4 * bodies.size());
    long awake_steps = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < w.steps(); ++k) {
      const float* v = w.step(k);
      for (std::size_t r = 0; r < bodies.size(); ++r) {
        bodies[r]->SetLinearVelocity(b2Vec2(v[3 * r], v[3 * r + 1]));
        bodies[r]->SetAngularVelocity(v[3 * r + 2]);
      }
      world.Step(w.time_step, 8, 3);
      for (std::size_t r = 0; r < bodies.size(); ++r) {
        const b2Body* b = bodies[r];
        state[4 * r] = b->GetPosition().x + b->GetLinearVelocity().x;
        state[4 * r + 1] = b->GetPosition().y + b->GetLinearVelocity().y;
        state[4 * r + 2] = b->GetAngle();
        awake_steps += b->IsAwake() ? 1 : 0;
      }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (wall < best) best = wall, contacts = listener.begun, awake = static_cast<double>(awake_steps) / w.steps();
  }
  std::printf("engine,threads,robots,steps,wall_s,ms_per_step,contacts,awake_bodies\n");
  std::printf("box2d-2.4.1,1,%d,%d,%.3f,%.4f,%ld,%.0f\n", w.robots(), w.steps(), best, 1000 * best / w.steps(), contacts,
              awake);
  return 0;
}
