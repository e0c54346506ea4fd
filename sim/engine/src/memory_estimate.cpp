#include "hexswarm/engine/memory_estimate.hpp"

#include <fstream>
#include <sstream>

namespace hexswarm {
namespace {

constexpr double kMiB = 1024.0 * 1024.0;

// The process with its libraries, OSMesa aside: it is loaded for the first frame (6.5 MiB measured for
// paper_fig4 without frames).
constexpr double kProcess = 6 * kMiB;
// Per cell: explore times, exploration counts, explorers, the searches' stamps and parents, the
// beliefs' explored maps: about a dozen 4-byte arrays.
constexpr double kPerCell = 48;
// Network sharing: the team's presence log, about 48 bytes a cell, and the beliefs' status tables.
// A network holds one belief; measured runs held about half as many belief objects as robots at their
// peak (4,505 for 10,000; 819 for 3,000), each with one 24-byte entry per robot.
constexpr double kPresencePerCell = 48;
constexpr double kBeliefObjectsPerRobot = 0.5;
constexpr double kTableEntry = 24;
// Any latency or loss: a belief per robot (its table and explored map), and under latency the packets
// waiting for their hop's end. In a dense team each robot's hellos cross the network one hop a tick and
// reach every robot from each neighbour relaying them: about 8-10 packets in flight per pair of robots at
// the peak (measured from a corner: 188k for 150 robots, 312k for 200, 942k for 300), at about 150 bytes
// each with their share of the packet and of the whole beliefs in flight.
constexpr double kPacketsInFlightPerRobotPair = 10;
constexpr double kPacketInFlight = 150;
// The motion level: a Box2D body, its fixture and contacts, and the robot's sensing state.
constexpr double kPerBody = 4096;
// Frames: libOSMesa and the LLVM it links (48 MiB resident once loaded), llvmpipe's JIT and buffers
// (64 MiB), then the canvas and a few frames queued for the encoder.
constexpr double kFramesFixed = (48 + 64) * kMiB;
constexpr double kQueuedFrames = 4;

std::string mib(double bytes) {
  std::ostringstream os;
  os.precision(0);
  os << std::fixed << bytes / kMiB << " MiB";
  return os.str();
}

}  // namespace

MemoryEstimate estimate_peak_memory(const Scenario& s, const std::string& level, bool frames, int runs_at_once) {
  const double cells = static_cast<double>(s.width) * s.height;
  const double robots = s.robot_count();
  std::ostringstream why;
  double run = cells * kPerCell;
  why << mib(cells * kPerCell) << " for " << static_cast<long long>(cells) << " cells";
  const bool gossip = s.comm.share == Share::Network && (s.comm.hop_latency > 0 || s.comm.loss > 0);
  if (gossip) {
    const double beliefs = robots * (robots * kTableEntry + cells / 8);
    const double in_flight =
        s.comm.hop_latency > 0 ? kPacketsInFlightPerRobotPair * robots * robots * kPacketInFlight : 0.0;
    run += cells * kPresencePerCell + beliefs + in_flight;
    why << ", " << mib(beliefs + cells * kPresencePerCell) << " for a belief per robot of "
        << static_cast<long long>(robots) << " (the radio's latency or loss)";
    if (in_flight > 0) why << ", " << mib(in_flight) << " for the packets in flight";
  } else if (s.comm.share == Share::Network) {
    const double tables = kBeliefObjectsPerRobot * robots * robots * kTableEntry;
    run += cells * kPresencePerCell + tables;
    why << ", " << mib(tables + cells * kPresencePerCell) << " for the beliefs of " << static_cast<long long>(robots)
        << " robots under network sharing";
  }
  if (level == "motion") {
    run += robots * kPerBody;
    why << ", " << mib(robots * kPerBody) << " for the bodies";
  }
  double total = kProcess + run * runs_at_once;
  if (runs_at_once > 1) why << ", times " << runs_at_once << " runs at once";
  if (frames) {
    const double frame_bytes = kFramesFixed + kQueuedFrames * s.render.width * s.render.height * 4.0;
    total += frame_bytes;
    why << ", " << mib(frame_bytes) << " for frames";
  }
  why << ", " << mib(kProcess) << " for the program";
  return {static_cast<std::uint64_t>(total), why.str()};
}

std::uint64_t available_memory() {
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string key;
    std::uint64_t kib = 0;
    if (fields >> key >> kib && key == "MemAvailable:") return kib * 1024;  // "MemAvailable:  123 kB"
  }
  return 0;
}

}  // namespace hexswarm
