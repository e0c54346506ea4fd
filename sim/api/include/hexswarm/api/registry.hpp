#pragma once
// The components a scenario can name: strategies, task allocators and pilots (the motion level's
// reactive behaviours). Each registers once, with its name, a one-line description, a factory and the
// schema of its options; the scenario reader validates the component's section (the top-level key named
// after it) through that schema, and nothing in sim/ names a component. behaviors/ registers the
// shipped ones (hexswarm/behaviors/components.hpp); a test or a plug-in adds its own to a copy.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hexswarm/api/options.hpp"
#include "hexswarm/api/pilot.hpp"
#include "hexswarm/api/strategy.hpp"
#include "hexswarm/api/tasks.hpp"

namespace hexswarm {

struct StrategyInfo {
  std::string name;
  // One line, reported beside the strategy's results (summary.json's strategy_note, compare.json's
  // note). A description that starts with "reconstruction" marks a model rebuilt from a paper whose
  // text is not available; charts label it so.
  std::string description;
  OptionSchema options;  // its scenario section, `name:`; none when empty
  std::function<std::unique_ptr<Strategy>(const Options&)> make;
};

struct AllocatorInfo {
  std::string name;
  std::string description;
  OptionSchema options;
  std::function<std::unique_ptr<TaskAllocator>(const Options&)> make;
};

struct PilotInfo {
  std::string name;
  std::string description;
  std::function<std::unique_ptr<Pilot>(const PilotParams&)> make;
};

class Registry {
 public:
  // A name taken twice by one kind, or a section name taken by two components, is a programming error
  // (std::logic_error).
  Registry& add(StrategyInfo info);
  Registry& add(AllocatorInfo info);
  Registry& add(PilotInfo info);

  // nullptr for a name not registered.
  const StrategyInfo* strategy(const std::string& name) const;
  const AllocatorInfo* allocator(const std::string& name) const;
  const PilotInfo* pilot(const std::string& name) const;

  // In the order registered; the first of each kind is the scenario's default.
  std::vector<std::string> strategy_names() const;
  std::vector<std::string> allocator_names() const;
  std::vector<std::string> pilot_names() const;

  struct Section {
    std::string name;  // the component's name, also its top-level scenario key
    const OptionSchema* schema;
  };
  // Every component with options, in the order registered.
  std::vector<Section> sections() const;

  // For `hexswarm list`: one line per component, "KIND NAME  description", names aligned.
  std::string listing() const;

 private:
  void check_section_name(const std::string& name, const OptionSchema& options) const;
  std::vector<StrategyInfo> strategies_;
  std::vector<AllocatorInfo> allocators_;
  std::vector<PilotInfo> pilots_;
};

}  // namespace hexswarm
