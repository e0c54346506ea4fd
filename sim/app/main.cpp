// hexswarm: the command line. This file is its wiring: the verbs (a file each, verbs.hpp) are added,
// the one chosen runs, and its errors become exit codes: 0 success; 1 a run that did not complete, a
// validation that found a fault, or an output that could not be written; 2 bad usage, a bad scenario or
// work that cannot fit in memory; 130 and 143 stopped by SIGINT and SIGTERM (docs/usage.md).
#include <signal.h>

#include <atomic>
#include <csignal>
#include <iostream>

#include "hexswarm/core/files.hpp"
#include "hexswarm/core/version.hpp"
#include "hexswarm/io/rcrs_import.hpp"
#include "verbs.hpp"

namespace hs = hexswarm;

namespace {

// SIGINT and SIGTERM ask the run to stop at its next tick (RunOptions::stop); the verb then removes its
// temporary files, writes nothing, and exits 128 + the signal's number. Lock-free atomics are safe to
// set from a signal handler.
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
extern "C" void on_signal(int signal) {
  g_signal.store(signal);
  g_stop.store(true);
}

void catch_stop_signals() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  for (const int signal : {SIGINT, SIGTERM}) sigaction(signal, &action, nullptr);
}

}  // namespace

const std::atomic<bool>& hs::app::stop_requested() { return g_stop; }

int main(int argc, char** argv) {
  catch_stop_signals();  // first: a signal that comes early must still leave nothing behind
  CLI::App app{"hexswarm: a swarm of robots with local radio searching a hexagonal map (Cui et al. 2004)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("hexswarm ") + hs::version());
  std::vector<hs::app::Verb> verbs = {hs::app::add_run(app), hs::app::add_compare(app), hs::app::add_validate(app),
                                      hs::app::add_list(app), hs::app::add_keys(app)};
  for (hs::app::Verb& v : hs::app::add_sweep_verbs(app)) verbs.push_back(std::move(v));
  for (hs::app::Verb& v : hs::app::add_import(app, std::vector<std::string>(argv, argv + argc))) verbs.push_back(v);
  verbs.push_back(hs::app::add_view(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    for (const hs::app::Verb& v : verbs)
      if (*v.command) return v.run();
    return 2;
  } catch (const hs::RunStopped&) {
    const int signal = g_signal.load();
    std::cerr << "hexswarm: " << app.get_subcommands().front()->get_name() << " stopped by "
              << (signal == SIGTERM ? "SIGTERM" : "SIGINT") << "; temporary files removed, nothing written\n";
    return 128 + signal;
  } catch (const hs::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const hs::ImportError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const hs::FileError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hexswarm: error: " << e.what() << "\n";
    return 1;
  }
}
