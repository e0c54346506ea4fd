#pragma once
// Reference: Yamauchi's nearest frontier with global communication and no connectivity rule. With a
// shared map every unexplored cell nearest to a robot borders explored space or the robot itself, so
// "nearest frontier" is "nearest unexplored cell nobody else has claimed". What local communication
// costs GEBEA is measured against this.
#include <memory>

#include "hexswarm/api/strategy.hpp"
#include "hexswarm/behaviors/cell_choice.hpp"

namespace hexswarm {

class Frontier final : public Strategy {
 public:
  std::string name() const override { return "frontier"; }
  bool needs_global_knowledge() const override { return true; }
  void reset(const StrategyContext& context) override;
  Command decide(const RobotView& view) override;

 private:
  const HexMap* map_ = nullptr;
  std::unique_ptr<PathFinder> paths_;
  std::unique_ptr<detail::FreeCellSearch> free_cells_;
};

}  // namespace hexswarm
