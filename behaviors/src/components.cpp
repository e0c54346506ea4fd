#include "hexswarm/behaviors/components.hpp"

#include "hexswarm/behaviors/cohesive.hpp"
#include "hexswarm/behaviors/frontier.hpp"
#include "hexswarm/behaviors/gebea.hpp"
#include "hexswarm/behaviors/oracle_allocation.hpp"
#include "hexswarm/behaviors/parallel_alignment.hpp"
#include "hexswarm/behaviors/reactive_pilot.hpp"
#include "hexswarm/behaviors/roaming_allocation.hpp"

namespace hexswarm {
namespace {

Registry make_shipped() {
  Registry r;
  // The first of each kind is a scenario's default.
  r.add(StrategyInfo{"gebea",
                     "the paper's gradual expansion-based exploring approach, its gaps filled as docs/model.md says",
                     Gebea::option_schema(), [](const Options& o) { return std::make_unique<Gebea>(o); }});
  r.add(StrategyInfo{"parallel_alignment",
                     "reconstruction: the original text (Schlecht, Altenburg et al. 2003) is not available; see "
                     "docs/model.md",
                     {},
                     [](const Options&) { return std::make_unique<ParallelAlignment>(); }});
  r.add(StrategyInfo{"cohesive",
                     "ours: a flexible front in lanes that keeps the team one network (docs/cohesive.md)",
                     Cohesive::option_schema(), [](const Options& o) { return std::make_unique<Cohesive>(o); }});
  r.add(StrategyInfo{"frontier", "reference: nearest frontier with global communication", {}, [](const Options&) {
                       return std::make_unique<Frontier>();
                     }});
  r.add(AllocatorInfo{"roaming",
                      "the paper's sub-task period roaming: robots hire each other for tasks over the ad hoc network",
                      {},
                      [](const Options&) { return std::make_unique<RoamingAllocation>(); }});
  r.add(AllocatorInfo{
      "oracle", "reference: hires with global knowledge of robots and tasks, without messages", {}, [](const Options&) {
        return std::make_unique<OracleAllocation>();
      }});
  r.add(PilotInfo{"reactive", "waypoint following with obstacle avoidance and a safety governor",
                  [](const PilotParams& p) { return std::make_unique<ReactivePilot>(p); }});
  r.add(PilotInfo{"none", "drives straight at the waypoint without avoidance: what avoidance buys",
                  [](const PilotParams& p) { return std::make_unique<StraightPilot>(p); }});
  return r;
}

}  // namespace

const Registry& shipped_components() {
  static const Registry registry = make_shipped();
  return registry;
}

}  // namespace hexswarm
