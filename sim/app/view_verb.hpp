#pragma once
// `hexswarm view DIR`: the replay viewer (render/viewer/) over a run's trace, served on 127.0.0.1, or
// written with the trace as one self-contained HTML file (docs/viewer.md).
#include <CLI/CLI.hpp>
#include <atomic>
#include <string>

namespace hexswarm::app {

struct ViewArgs {
  std::string dir;
  int port = 0;      // 0: any free port
  std::string html;  // when set, write this file instead of serving
};

CLI::App* add_view(CLI::App& app, ViewArgs& args);
// Serves until `stop` is set (SIGINT, SIGTERM), or writes the HTML file. Throws ScenarioError for a
// DIR without a trace, std::runtime_error when the port cannot be had or the file written.
int run_view(const ViewArgs& args, const std::atomic<bool>& stop);

}  // namespace hexswarm::app
