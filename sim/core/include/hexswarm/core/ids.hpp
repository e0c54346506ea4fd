#pragma once
#include <cstdint>

namespace hexswarm {

// Cells and robots are referred to by stable integer ids, never by pointer: cell id = row * width + col,
// robot ids run 0..n-1 in the order the scenario lists them.
using CellId = std::int32_t;
using RobotId = std::int32_t;
using Tick = std::int32_t;

inline constexpr CellId kNoCell = -1;
inline constexpr RobotId kNoRobot = -1;

}  // namespace hexswarm
