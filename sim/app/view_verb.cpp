// `hexswarm view DIR`: the replay viewer over a run's trace, served on 127.0.0.1, or written with the
// trace as one self-contained HTML file (docs/viewer.md).
#include <iostream>
#include <memory>

#include "hexswarm/usecases/view.hpp"
#include "verbs.hpp"

namespace hexswarm::app {

Verb add_view(CLI::App& app) {
  struct ViewArgs {
    std::string dir;
    int port = 0;      // 0: any free port
    std::string html;  // when set, write this file instead of serving
  };
  auto a = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand("view", "replay a traced run in the browser (run --trace first)");
  cmd->add_option("DIR", a->dir, "a run's directory with trace.jsonl.gz, or one holding several")->required();
  cmd->add_option("--port", a->port, "the port on 127.0.0.1 (default: any free one)")->check(CLI::Range(0, 65535));
  cmd->add_option("--html", a->html, "write one self-contained HTML file (viewer and trace) instead of serving")
      ->type_name("FILE");
  return {cmd, [a] {
            if (!a->html.empty()) {
              const std::size_t bytes = usecases::write_view_html(a->dir, a->html);
              std::cout << "wrote " << a->html << " (" << bytes / 1024 << " KB): open it in a browser\n";
              return 0;
            }
            usecases::serve_view(a->dir, a->port, stop_requested(), [](int port, const std::string& root) {
              std::cout << "http://127.0.0.1:" << port << "/" << std::endl;
              std::cerr << "serving " << root << " read-only; Ctrl-C stops\n";
            });
            return 0;
          }};
}

}  // namespace hexswarm::app
