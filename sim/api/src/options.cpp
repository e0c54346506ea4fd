#include "hexswarm/api/options.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "hexswarm/core/words.hpp"

namespace hexswarm {
namespace {

std::string shortest(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

OptionSpec spec_of(std::string key, OptionType type, OptionValue fallback) {
  OptionSpec s;
  s.key = std::move(key);
  s.type = type;
  s.fallback = std::move(fallback);
  return s;
}

}  // namespace

std::string OptionSpec::type_text() const {
  switch (type) {
    case OptionType::Integer:
      return "integer";
    case OptionType::Real:
      return "number";
    case OptionType::Boolean:
      return "boolean";
    case OptionType::Choice:
      return "choice";
    case OptionType::Text:
      return "text";
    case OptionType::Structured:
      return type_name;
    case OptionType::Section:
      return "section";
  }
  return "";
}

std::string OptionSpec::default_as_text() const {
  if (required) return "required";
  if (type == OptionType::Structured || type == OptionType::Section) return default_text.empty() ? "-" : default_text;
  if (const auto* i = std::get_if<long long>(&fallback)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&fallback)) return shortest(*d);
  if (const auto* b = std::get_if<bool>(&fallback)) return *b ? "true" : "false";
  const auto& s = std::get<std::string>(fallback);
  return s.empty() ? "\"\"" : s;
}

std::string OptionSpec::range_as_text() const {
  switch (type) {
    case OptionType::Integer:
      return std::to_string(static_cast<long long>(min)) + ".." + std::to_string(static_cast<long long>(max));
    case OptionType::Real:
      return "[" + shortest(min) + ", " + shortest(max) + (max_inclusive ? "]" : ")");
    case OptionType::Choice:
      return join(choices, "|");
    case OptionType::Structured:
      return range_text.empty() ? "-" : range_text;
    case OptionType::Boolean:
    case OptionType::Text:
    case OptionType::Section:
      return "-";
  }
  return "-";
}

OptionSchema& OptionSchema::add(OptionSpec spec) {
  if (find(spec.key)) throw std::logic_error("option '" + spec.key + "' is declared twice");
  specs_.push_back(std::move(spec));
  return *this;
}

OptionSchema& OptionSchema::integer(std::string key, long long fallback, long long min, long long max,
                                    std::string doc) {
  OptionSpec s = spec_of(std::move(key), OptionType::Integer, fallback);
  s.min = static_cast<double>(min);
  s.max = static_cast<double>(max);
  s.doc = std::move(doc);
  return add(std::move(s));
}

OptionSchema& OptionSchema::real(std::string key, double fallback, double min, double max_exclusive, std::string doc) {
  OptionSpec s = spec_of(std::move(key), OptionType::Real, fallback);
  s.min = min;
  s.max = max_exclusive;
  s.doc = std::move(doc);
  return add(std::move(s));
}

OptionSchema& OptionSchema::real_upto(std::string key, double fallback, double min, double max, std::string doc) {
  real(std::move(key), fallback, min, max, std::move(doc));
  specs_.back().max_inclusive = true;
  return *this;
}

OptionSchema& OptionSchema::boolean(std::string key, bool fallback, std::string doc) {
  OptionSpec s = spec_of(std::move(key), OptionType::Boolean, fallback);
  s.doc = std::move(doc);
  return add(std::move(s));
}

OptionSchema& OptionSchema::choice(std::string key, std::string fallback, std::vector<std::string> choices,
                                   std::string doc) {
  if (std::find(choices.begin(), choices.end(), fallback) == choices.end())
    throw std::logic_error("option '" + key + "': its default is not one of its choices");
  OptionSpec s = spec_of(std::move(key), OptionType::Choice, std::move(fallback));
  s.choices = std::move(choices);
  s.doc = std::move(doc);
  return add(std::move(s));
}

OptionSchema& OptionSchema::text(std::string key, std::string fallback, std::string doc) {
  OptionSpec s = spec_of(std::move(key), OptionType::Text, std::move(fallback));
  s.doc = std::move(doc);
  return add(std::move(s));
}

OptionSchema& OptionSchema::structured(std::string key, std::string type_name, std::string default_text,
                                       std::string range_text, std::string doc) {
  OptionSpec s = spec_of(std::move(key), OptionType::Structured, std::string{});
  s.type_name = std::move(type_name);
  s.default_text = std::move(default_text);
  s.range_text = std::move(range_text);
  s.doc = std::move(doc);
  return add(std::move(s));
}

OptionSchema& OptionSchema::section(std::string key, std::string doc) {
  OptionSpec s = spec_of(std::move(key), OptionType::Section, std::string{});
  s.doc = std::move(doc);
  return add(std::move(s));
}

OptionSchema& OptionSchema::required() {
  specs_.back().required = true;
  return *this;
}

std::vector<std::string> OptionSchema::keys() const {
  std::vector<std::string> out;
  for (const auto& s : specs_) out.push_back(s.key);
  return out;
}

const OptionSpec* OptionSchema::find(const std::string& key) const {
  const auto it = std::find_if(specs_.begin(), specs_.end(), [&](const OptionSpec& s) { return s.key == key; });
  return it == specs_.end() ? nullptr : &*it;
}

Options::Options(const OptionSchema& schema) {
  for (const auto& s : schema.specs())
    if (s.type != OptionType::Structured && s.type != OptionType::Section) values_.emplace_back(s.key, s.fallback);
}

void Options::set(const std::string& key, OptionValue value) {
  for (auto& [k, v] : values_)
    if (k == key) {
      if (v.index() != value.index()) throw std::logic_error("option '" + key + "' set as the wrong type");
      v = std::move(value);
      return;
    }
  throw std::logic_error("no option '" + key + "'");
}

const OptionValue& Options::at(const std::string& key) const {
  for (const auto& [k, v] : values_)
    if (k == key) return v;
  throw std::logic_error("no option '" + key + "'");
}

template <class T>
const T& Options::get(const std::string& key) const {
  const T* v = std::get_if<T>(&at(key));
  if (!v) throw std::logic_error("option '" + key + "' read as the wrong type");
  return *v;
}

template const long long& Options::get<long long>(const std::string&) const;
template const double& Options::get<double>(const std::string&) const;
template const bool& Options::get<bool>(const std::string&) const;
template const std::string& Options::get<std::string>(const std::string&) const;

}  // namespace hexswarm
