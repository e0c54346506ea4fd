#pragma once
// Reading YAML with errors that name the file, line, column and key: what the scenario reader and the
// sweep reader share. Private to scenario_io, which keeps yaml-cpp to itself.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "hexswarm/api/options.hpp"
#include "hexswarm/api/scenario.hpp"
#include "hexswarm/core/files.hpp"
#include "hexswarm/io/scenario_reader.hpp"

namespace hexswarm::reading {

// yaml-cpp notices an unclosed { or [ only where the flow should have ended, often a line later: name
// where the innermost bracket still open at that point was opened. Quotes and comments are skipped.
inline std::string unclosed_bracket(const std::string& text, const YAML::Mark& at) {
  struct Open {
    char bracket;
    int line, column;
  };
  std::vector<Open> open;
  int line = 0, column = 0;
  char quote = 0;
  bool comment = false;
  for (std::size_t i = 0; i < text.size() && (line < at.line || (line == at.line && column < at.column)); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      column = 0;
      comment = false;
      continue;
    }
    if (quote) {
      if (c == quote) quote = 0;
    } else if (!comment) {
      if (c == '#' && (column == 0 || text[i - 1] == ' '))
        comment = true;
      else if (c == '"' || c == '\'')
        quote = c;
      else if (c == '{' || c == '[')
        open.push_back({c, line, column});
      else if ((c == '}' || c == ']') && !open.empty())
        open.pop_back();
    }
    ++column;
  }
  if (open.empty()) return "";
  return std::string("; the '") + open.back().bracket + "' opened at line " + std::to_string(open.back().line + 1) +
         ", column " + std::to_string(open.back().column + 1) + " is not closed";
}

// The schema of one item of a list ("tasks[]"), not of a section's mapping.
inline bool item_schema(const std::string& schema_key) { return !schema_key.empty() && schema_key.back() == ']'; }

class Reader {
 public:
  Reader(std::string source, std::vector<Override> overrides, std::vector<SchemaSection> schema)
      : source_(std::move(source)), overrides_(std::move(overrides)), schema_(std::move(schema)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& msg) const {
    // A key an override wrote, or the first key of a path an override created, is the override's fault.
    const auto by = std::find_if(overrides_.begin(), overrides_.end(), [&](const Override& o) {
      return o.path == key || (!key.empty() && o.path.rfind(key + ".", 0) == 0) || key.rfind(o.path + ".", 0) == 0;
    });
    if (by != overrides_.end()) throw ScenarioError(by->error(key, msg));
    std::ostringstream os;
    os << source_;
    if (node.IsDefined() && node.Mark().line >= 0) os << ':' << node.Mark().line + 1 << ':' << node.Mark().column + 1;
    os << ": error: " << (key.empty() ? "" : key + ": ") << msg;
    throw ScenarioError(os.str());
  }

  const OptionSchema& schema(const std::string& schema_key) const {
    for (const auto& s : schema_)
      if (s.path == schema_key) return s.schema;
    throw std::logic_error("no schema for '" + schema_key + "'");
  }

  // A mapping's key as text; a key that is itself a list or a mapping is an error.
  std::string key_text(const YAML::Node& key, const std::string& path) const {
    if (!key.IsScalar()) fail(key, path, "a key must be a single word");
    return key.Scalar();
  }

  // Every key of a mapping given once: YAML parsers keep the first of two and drop the other silently.
  void check_unique(const YAML::Node& map, const std::string& path) const {
    std::map<std::string, int> first_line;
    for (const auto& kv : map) {
      const std::string key = key_text(kv.first, path);
      const auto [it, inserted] = first_line.emplace(key, kv.first.Mark().line + 1);
      if (!inserted)
        fail(kv.first, path.empty() ? key : path + "." + key,
             "given twice, here and on line " + std::to_string(it->second));
    }
  }

  void check_keys(const YAML::Node& map, const std::string& path, const std::string& schema_key) const {
    if (!map.IsMap()) fail(map, path, "expected a mapping of keys");
    check_unique(map, path);
    for (const auto& kv : map) check_key(kv.first, path, schema_key);
  }

  // One key of a mapping: known to its schema, or an error suggesting the nearest one.
  void check_key(const YAML::Node& key_node, const std::string& path, const std::string& schema_key) const {
    const auto allowed = schema(schema_key).keys();
    const std::string key = key_node.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) return;
    std::string msg = "unknown key '" + key + "'";
    const std::string near = nearest_word(key, allowed);
    // Within a list item a key of some section is more likely a wrong item than a wrong place.
    const std::string elsewhere = near.empty() && !item_schema(schema_key) ? section_with(key) : "";
    if (!near.empty()) msg += "; did you mean '" + near + "'?";
    if (!elsewhere.empty()) msg += "; did you mean '" + elsewhere + "." + key + "'?";
    fail(key_node, path.empty() ? key : path + "." + key, msg);
  }

  // Every error section() would stop at the first of: each unknown key and each bad value, in order.
  std::vector<std::string> section_errors(const YAML::Node& node, const std::string& path,
                                          const std::string& schema_key) const {
    std::vector<std::string> out;
    auto keep = [&](auto&& read) {
      try {
        read();
      } catch (const ScenarioError& e) {
        out.emplace_back(e.what());
      }
    };
    if (!node) return out;
    keep([&] {
      if (!node.IsMap()) fail(node, path, "expected a mapping of keys");
      check_unique(node, path);
    });
    if (!out.empty()) return out;
    for (const auto& kv : node) keep([&] { check_key(kv.first, path, schema_key); });
    for (const OptionSpec& spec : schema(schema_key).specs()) {
      const std::string full = path.empty() ? spec.key : path + "." + spec.key;
      if (spec.required && !node[spec.key]) keep([&] { fail(node, full, "missing required key"); });
      if (spec.type == OptionType::Structured || spec.type == OptionType::Section || !node[spec.key]) continue;
      keep([&] { value(node[spec.key], full, spec); });
    }
    return out;
  }

  // One scalar key of a mapping, read and checked as its spec says.
  OptionValue value(const YAML::Node& n, const std::string& key, const OptionSpec& spec) const {
    switch (spec.type) {
      case OptionType::Integer:
        return integer(n, key, static_cast<long long>(spec.min), static_cast<long long>(spec.max));
      case OptionType::Real:
        return real(n, key, spec.min, spec.max, spec.max_inclusive);
      case OptionType::Boolean: {
        bool v = false;
        refuse_quoted(n, key, "true or false");
        if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(n, key, "expected true or false");
        return v;
      }
      case OptionType::Choice:
        return word(n, key, spec.choices);
      case OptionType::Text:
        return text(n, key);
      case OptionType::Structured:
      case OptionType::Section:
        break;
    }
    throw std::logic_error("key '" + key + "' is read by hand");
  }

  // A section's scalar keys, checked against its schema; defaults for what the section leaves out (and
  // for the whole section when `node` is absent). Structured keys are the caller's to read.
  Options section(const YAML::Node& node, const std::string& path, const std::string& schema_key) const {
    const OptionSchema& sch = schema(schema_key);
    Options out(sch);
    if (!node) return out;
    const std::vector<std::string> errors = section_errors(node, path, schema_key);
    if (!errors.empty()) throw ScenarioError(errors.front());
    for (const OptionSpec& spec : sch.specs()) {
      const std::string full = path.empty() ? spec.key : path + "." + spec.key;
      if (spec.type == OptionType::Structured || spec.type == OptionType::Section || !node[spec.key]) continue;
      out.set(spec.key, value(node[spec.key], full, spec));
    }
    return out;
  }

  // A quoted scalar ("4", '0.1', "true") is text in YAML: a number or a flag written so is refused, as
  // the same value would be in any YAML-typed tool, rather than read as if unquoted.
  void refuse_quoted(const YAML::Node& n, const std::string& key, const std::string& expected) const {
    if (n.IsScalar() && n.Tag() == "!")
      fail(n, key, "expected " + expected + ", got the quoted text \"" + n.Scalar() + "\"; write it without quotes");
  }

  long long integer(const YAML::Node& n, const std::string& key, long long lo, long long hi) const {
    long long v = 0;
    refuse_quoted(n, key, "an integer");
    if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v)) fail(n, key, "expected an integer");
    if (v < lo || v > hi)
      fail(n, key,
           "must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " + std::to_string(v));
    return v;
  }

  int integer32(const YAML::Node& n, const std::string& key, int lo, int hi) const {
    return static_cast<int>(integer(n, key, lo, hi));
  }

  // The max of a [min, max] pair: at most `hi`, and not below the min, which is said as such.
  int ordered_max(const YAML::Node& n, const std::string& key, int min, int hi) const {
    const long long v = integer(n, key, std::numeric_limits<int>::min(), hi);
    if (v < min)
      fail(n, key,
           "the max, " + std::to_string(v) + ", is below the min, " + std::to_string(min) + ": write [min, max]");
    return static_cast<int>(v);
  }

  double real(const YAML::Node& n, const std::string& key, double lo, double hi, bool inclusive) const {
    double v = 0;
    refuse_quoted(n, key, "a number");
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) fail(n, key, "expected a number");
    if (inclusive && !(v >= lo && v <= hi))
      fail(n, key, "must be between " + shortest(lo) + " and " + shortest(hi) + ", got " + shortest(v));
    if (!inclusive && !(v >= lo && v < hi))
      fail(n, key, "must be at least " + shortest(lo) + " and below " + shortest(hi) + ", got " + shortest(v));
    return v;
  }

  std::string word(const YAML::Node& n, const std::string& key, const std::vector<std::string>& choices) const {
    if (!n.IsScalar()) fail(n, key, "expected one of: " + join(choices));
    const std::string v = n.as<std::string>();
    if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
    fail(n, key, "unknown value '" + v + "'" + suggestion(v, choices, "; expected one of: " + join(choices)));
  }

  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a single word or number");
    return n.as<std::string>();
  }

  Offset cell(const YAML::Node& n, const std::string& key, int width, int height) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, key, "expected a cell as [col, row]");
    return {integer32(n[0], key, 0, width - 1), integer32(n[1], key, 0, height - 1)};
  }

  static std::string shortest(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  }

 private:
  // The section (a top-level key) whose mapping allows `key`, for a key written in the wrong place; empty
  // when none or several do. Schemas of list items are left out: their keys are not a path.
  std::string section_with(const std::string& key) const {
    std::string found;
    for (const auto& [section, sch] : schema_) {
      if (section.empty() || item_schema(section) || !sch.find(key)) continue;
      if (!found.empty()) return "";
      found = section;
    }
    return found;
  }

  std::string source_;
  std::vector<Override> overrides_;
  std::vector<SchemaSection> schema_;
};

// A scenario or sweep file's whole text: one that cannot be read is a bad scenario.
inline std::string read_input(const std::string& path) {
  try {
    return read_file(path);
  } catch (const FileError& e) {
    throw ScenarioError(e.what());
  }
}

// `text` parsed, or a ScenarioError naming `source`, the line and column, and an unclosed bracket.
inline YAML::Node load_yaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                        ": error: " + e.msg + unclosed_bracket(text, e.mark));
  }
}

// Writes `o` into the tree at its key path, creating the mappings on the way.
void apply_override(YAML::Node& root, const Override& o);

// The scenario a tree holds, as YAML in one canonical form (yaml-cpp's emitter).
inline std::string emitted(const YAML::Node& root) {
  YAML::Emitter e;
  e << root;
  return std::string(e.c_str()) + "\n";
}

// The scenario held by `root` (which overrides change in place), read as parse_scenario reads text.
LoadedScenario read_scenario(YAML::Node root, const std::string& source, const std::vector<Override>& overrides,
                             const Registry& registry);

}  // namespace hexswarm::reading
