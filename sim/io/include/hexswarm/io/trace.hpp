#pragma once
// A run's trace for the replay viewer (docs/trace.md): a gzip-compressed file of JSON lines, a header
// line then one line per traced frame, each frame holding what changed since the one before: cells,
// robots, radio links, tasks and the traced robots' beliefs.
#include <memory>
#include <string>
#include <vector>

#include "hexswarm/api/frame.hpp"
#include "hexswarm/api/scenario.hpp"

namespace hexswarm {

struct TraceInfo {
  std::string scenario;
  std::string strategy;
  std::string level;
  std::uint64_t seed = 0;
  std::vector<RobotId> beliefs;  // the robots whose beliefs the trace holds
  int every = 1;                 // RunOptions::trace_every
  Provenance provenance;         // the scenario's
};

// The robots whose beliefs a trace holds unless told: every robot of a team the size of the paper's (up
// to 64), none of a larger one (the beliefs of thousands would make the trace a copy of the map per robot
// per tick).
std::vector<RobotId> default_traced_beliefs(int robots);

// Writes a trace as frames come (RunOptions::trace). Throws std::runtime_error when the file cannot be
// written; close() must be called for a whole file (a destroyed writer leaves a truncated one, which the
// caller's temporary directory removes).
class TraceWriter final : public FrameSink {
 public:
  TraceWriter(const std::string& path, TraceInfo info);
  ~TraceWriter() override;
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;
  void frame(const Frame& f) override;
  void close();

 private:
  struct State;
  std::unique_ptr<State> s_;
};

// Reads a trace back, one JSON text per line (the header first): for tests and tools.
std::vector<std::string> read_trace_lines(const std::string& path);

}  // namespace hexswarm
