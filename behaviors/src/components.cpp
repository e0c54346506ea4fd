#include "hexswarm/behaviors/components.hpp"

namespace hexswarm {

// Each component's own file says all of what it is, in one function: its name, its description, its
// options and how to make it. This list says only which components ship and in which order; the first
// of each kind is a scenario's default, and `hexswarm list` keeps the order. A new component is one file
// and one line here (docs/architecture.md says why not a registration in the component's file alone).
StrategyInfo gebea_info();               // gebea.cpp
StrategyInfo parallel_alignment_info();  // parallel_alignment.cpp
StrategyInfo cohesive_info();            // cohesive.cpp
StrategyInfo frontier_info();            // frontier.cpp
AllocatorInfo roaming_info();            // roaming_allocation.cpp
AllocatorInfo oracle_info();             // oracle_allocation.cpp
PilotInfo reactive_info();               // reactive_pilot.cpp
PilotInfo straight_info();               // reactive_pilot.cpp

namespace {

Registry make_shipped() {
  Registry r;
  r.add(gebea_info());
  r.add(parallel_alignment_info());
  r.add(cohesive_info());
  r.add(frontier_info());
  r.add(roaming_info());
  r.add(oracle_info());
  r.add(reactive_info());
  r.add(straight_info());
  return r;
}

}  // namespace

const Registry& shipped_components() {
  static const Registry registry = make_shipped();
  return registry;
}

}  // namespace hexswarm
