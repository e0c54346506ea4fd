#include "hexswarm/api/registry.hpp"

#include <algorithm>
#include <stdexcept>

namespace hexswarm {
namespace {

template <class Info>
const Info* find_named(const std::vector<Info>& infos, const std::string& name) {
  const auto it = std::find_if(infos.begin(), infos.end(), [&](const Info& i) { return i.name == name; });
  return it == infos.end() ? nullptr : &*it;
}

template <class Info>
std::vector<std::string> names_of(const std::vector<Info>& infos) {
  std::vector<std::string> out;
  for (const auto& i : infos) out.push_back(i.name);
  return out;
}

template <class Info>
void add_named(std::vector<Info>& infos, Info info, const char* kind) {
  if (info.name.empty() || !info.make) throw std::logic_error(std::string(kind) + ": a name and a factory are needed");
  if (find_named(infos, info.name)) throw std::logic_error(std::string(kind) + " '" + info.name + "' registered twice");
  infos.push_back(std::move(info));
}

}  // namespace

void Registry::check_section_name(const std::string& name, const OptionSchema& options) const {
  if (options.empty()) return;
  for (const Section& s : sections())
    if (s.name == name) throw std::logic_error("two components with options are named '" + name + "'");
}

Registry& Registry::add(StrategyInfo info) {
  check_section_name(info.name, info.options);
  add_named(strategies_, std::move(info), "strategy");
  return *this;
}

Registry& Registry::add(AllocatorInfo info) {
  check_section_name(info.name, info.options);
  add_named(allocators_, std::move(info), "allocator");
  return *this;
}

Registry& Registry::add(PilotInfo info) {
  add_named(pilots_, std::move(info), "pilot");
  return *this;
}

const StrategyInfo* Registry::strategy(const std::string& name) const { return find_named(strategies_, name); }
const AllocatorInfo* Registry::allocator(const std::string& name) const { return find_named(allocators_, name); }
const PilotInfo* Registry::pilot(const std::string& name) const { return find_named(pilots_, name); }

std::vector<std::string> Registry::strategy_names() const { return names_of(strategies_); }
std::vector<std::string> Registry::allocator_names() const { return names_of(allocators_); }
std::vector<std::string> Registry::pilot_names() const { return names_of(pilots_); }

std::vector<Registry::Section> Registry::sections() const {
  std::vector<Section> out;
  for (const auto& s : strategies_)
    if (!s.options.empty()) out.push_back({s.name, &s.options});
  for (const auto& a : allocators_)
    if (!a.options.empty()) out.push_back({a.name, &a.options});
  return out;
}

std::string Registry::listing() const {
  std::size_t width = 0;
  for (const auto& n : strategy_names()) width = std::max(width, n.size());
  for (const auto& n : allocator_names()) width = std::max(width, n.size());
  for (const auto& n : pilot_names()) width = std::max(width, n.size());
  std::string out;
  auto line = [&](const char* kind, const std::string& name, const std::string& description) {
    std::string k = kind;
    k.resize(9, ' ');  // "allocator" is the longest kind
    out += k + " " + name + std::string(width - name.size() + 2, ' ') + description + "\n";
  };
  for (const auto& s : strategies_) line("strategy", s.name, s.description);
  for (const auto& a : allocators_) line("allocator", a.name, a.description);
  for (const auto& p : pilots_) line("pilot", p.name, p.description);
  return out;
}

}  // namespace hexswarm
