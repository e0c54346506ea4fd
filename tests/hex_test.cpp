#include <gtest/gtest.h>

#include "hexswarm/sim/hex.hpp"

namespace hexswarm {
TEST(Hex, Placeholder) { EXPECT_EQ(hex_distance(Offset{0, 0}, Offset{1, 0}), 1); }
}
