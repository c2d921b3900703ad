#include "config/assignments.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "config/name_list.hpp"
#include "config/units.hpp"

namespace dmls::config {

namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

/// The numeric simulation key of that name, else nullptr.
const KeySpec* simulation_key(const Schema& schema, const std::string& name) {
  const KeySpec* spec = schema.find_key(name);
  if (spec == nullptr || !spec->is_numeric()) return nullptr;
  const Section* section = schema.find_section(spec->section());
  if (section == nullptr || section->is_table_array || section->campaign_only ||
      section->calibration_only) {
    return nullptr;
  }
  return spec;
}

}  // namespace

std::vector<Assignment> parse_assignments(const std::string& text, const Schema& schema) {
  std::vector<Assignment> assignments;
  std::set<std::string> seen;
  for (const std::string& part : name_list(text)) {
    const auto equals = part.find('=');
    if (equals == std::string::npos) {
      throw std::invalid_argument(fmt::format("'{}' is not an assignment \"key = value\"", part));
    }
    const std::string key = trimmed(part.substr(0, equals));
    const std::string written = trimmed(part.substr(equals + 1));
    const KeySpec* spec = simulation_key(schema, key);
    if (spec == nullptr) {
      throw std::invalid_argument(
          fmt::format("'{}' is not a numeric key of a simulation input", key));
    }
    if (!seen.insert(key).second) {
      throw std::invalid_argument(fmt::format("'{}' is set twice", key));
    }
    double value = 0.0;
    try {
      value = quantity_to_si(written, spec->unit);
    } catch (const std::exception& problem) {
      throw std::invalid_argument(fmt::format("{}: '{}': {}", key, written, problem.what()));
    }
    if (!std::isfinite(value) || !spec->range.contains(value)) {
      throw std::invalid_argument(fmt::format("{} = {} is outside the key's range", key, written));
    }
    if (spec->kind == Kind::integer && value != std::round(value)) {
      throw std::invalid_argument(fmt::format("{} = {} is not a whole number", key, written));
    }
    assignments.push_back({key, value, written});
  }
  if (assignments.empty()) throw std::invalid_argument("no assignment \"key = value\" is given");
  return assignments;
}

}  // namespace dmls::config
