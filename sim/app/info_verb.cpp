// `hexswarm list` (the registered components) and `hexswarm keys` (every scenario key).
#include <iostream>
#include <memory>

#include "hexswarm/io/scenario_reader.hpp"
#include "verbs.hpp"

namespace hexswarm::app {

Verb add_list(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("list", "print the registered strategies, task allocators and pilots");
  return {cmd, [] {
            std::cout << registry().listing();
            return 0;
          }};
}

Verb add_keys(CLI::App& app) {
  struct KeysArgs {
    std::string section;
    bool markdown = false;
  };
  auto a = std::make_shared<KeysArgs>();
  CLI::App* cmd = app.add_subcommand("keys", "print every scenario key: path, type, default, range or choices, doc");
  cmd->add_option("SECTION", a->section, "only the keys of this section (map, comm, gebea, ...)");
  cmd->add_flag("--markdown", a->markdown, "as the Markdown table of docs/scenario-keys.md");
  return {cmd, [a] {
            std::cout << (a->markdown ? keys_markdown(registry()) : keys_listing(registry(), a->section));
            return 0;
          }};
}

}  // namespace hexswarm::app
