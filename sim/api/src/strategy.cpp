#include "hexswarm/api/strategy.hpp"

namespace hexswarm {

std::string Command::text() const {
  switch (kind) {
    case Kind::Explore:
      return "explore " + std::to_string(target);
    case Kind::Move: {
      std::string out = "move to " + std::to_string(target) + " via";
      for (CellId c : path) out += " " + std::to_string(c);
      return out;
    }
    case Kind::Wait:
      return target == kNoCell ? "wait" : "wait keeping " + std::to_string(target);
  }
  return "?";
}

}  // namespace hexswarm
