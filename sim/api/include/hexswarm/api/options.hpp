#pragma once
// A component's options, as ARGoS controllers read their own <params>: the component owns a schema (key,
// type, default, range or choices, one-line doc), the scenario reader validates the component's section
// of a scenario through it, and the component reads the validated values back by key. The scenario's
// own sections (map, robots, comm, ...) are described by the same schemas, so that `hexswarm keys`
// prints every key from one source.
#include <string>
#include <variant>
#include <vector>

namespace hexswarm {

using OptionValue = std::variant<long long, double, bool, std::string>;

enum class OptionType {
  Integer,  // within [min, max]
  Real,     // within [min, max), or [min, max] when max_inclusive
  Boolean,
  Choice,  // one of `choices`
  Text,    // any single word or number
  // Read by the scenario reader itself (a cell, a list, a mapping): only documented here, in
  // type_name, default_text and range_text.
  Structured,
  Section,  // a mapping with a schema of its own, listed under the section's name
};

struct OptionSpec {
  std::string key;
  OptionType type = OptionType::Integer;
  OptionValue fallback;  // the default, for every type but Structured
  double min = 0, max = 0;
  bool max_inclusive = false;
  bool required = false;
  std::vector<std::string> choices;
  std::string doc;
  std::string type_name;     // Structured only: how a value is written, e.g. "[col, row]"
  std::string default_text;  // Structured only
  std::string range_text;    // Structured only

  // For `hexswarm keys`: "integer", "1..4096", "alarm", and so on.
  std::string type_text() const;
  std::string default_as_text() const;
  std::string range_as_text() const;
};

class OptionSchema {
 public:
  OptionSchema& integer(std::string key, long long fallback, long long min, long long max, std::string doc);
  OptionSchema& real(std::string key, double fallback, double min, double max_exclusive, std::string doc);
  OptionSchema& real_upto(std::string key, double fallback, double min, double max, std::string doc);
  OptionSchema& boolean(std::string key, bool fallback, std::string doc);
  OptionSchema& choice(std::string key, std::string fallback, std::vector<std::string> choices, std::string doc);
  OptionSchema& text(std::string key, std::string fallback, std::string doc);
  OptionSchema& structured(std::string key, std::string type_name, std::string default_text, std::string range_text,
                           std::string doc);
  OptionSchema& section(std::string key, std::string doc);
  // The key declared last has no default: a scenario must give it.
  OptionSchema& required();

  const std::vector<OptionSpec>& specs() const { return specs_; }
  std::vector<std::string> keys() const;
  const OptionSpec* find(const std::string& key) const;
  bool empty() const { return specs_.empty(); }

 private:
  OptionSchema& add(OptionSpec spec);
  std::vector<OptionSpec> specs_;
};

// Validated values of one schema, every key holding its default until a scenario sets it. Asking for a
// key the schema does not have, or as the wrong type, is a programming error (std::logic_error).
class Options {
 public:
  Options() = default;
  explicit Options(const OptionSchema& schema);

  void set(const std::string& key, OptionValue value);
  long long integer(const std::string& key) const { return get<long long>(key); }
  double real(const std::string& key) const { return get<double>(key); }
  bool boolean(const std::string& key) const { return get<bool>(key); }
  const std::string& word(const std::string& key) const { return get<std::string>(key); }

 private:
  template <class T>
  const T& get(const std::string& key) const;
  const OptionValue& at(const std::string& key) const;
  std::vector<std::pair<std::string, OptionValue>> values_;
};

}  // namespace hexswarm
