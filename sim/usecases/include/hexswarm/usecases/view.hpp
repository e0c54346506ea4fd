#pragma once
// The replay viewer (render/viewer/) over a run's trace, as `hexswarm view` gives it: served on
// 127.0.0.1, or written with the trace as one self-contained HTML file (docs/viewer.md).
#include <atomic>
#include <cstddef>
#include <functional>
#include <string>

namespace hexswarm::usecases {

// Writes `path` from the one trace under `dir`; returns its size in bytes. Throws ScenarioError for a
// `dir` without exactly one trace.
std::size_t write_view_html(const std::string& dir, const std::string& path);

// Serves the traces under `dir` read-only on 127.0.0.1:`port` (0: any free port) until `stop` is set;
// `serving(port, root)` is called once it listens. Throws ScenarioError for a `dir` without a trace,
// std::runtime_error when the port cannot be had.
void serve_view(const std::string& dir, int port, const std::atomic<bool>& stop,
                const std::function<void(int port, const std::string& root)>& serving);

}  // namespace hexswarm::usecases
