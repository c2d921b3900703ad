#include "schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace dmls::config {

bool Range::contains(double number) const {
  if (!std::isfinite(number)) return false;
  const bool above_min = min_open ? number > min : number >= min;
  const bool below_max = max_open ? number < max : number <= max;
  return above_min && below_max;
}

bool Range::is_unbounded() const {
  return std::isinf(min) && std::isinf(max);
}

std::string Range::describe(const std::function<std::string(double)>& bound_text) const {
  const auto bound = [&](double number) {
    if (std::isinf(number)) return std::string(number < 0 ? "-inf" : "inf");
    return bound_text ? bound_text(number) : fmt::format("{:.10g}", number);
  };
  const bool open_min = min_open || std::isinf(min);
  const bool open_max = max_open || std::isinf(max);
  return fmt::format("{}{}, {}{}", open_min ? '(' : '[', bound(min), bound(max),
                     open_max ? ')' : ']');
}

std::string KeySpec::section() const {
  const auto dot = name.rfind('.');
  return dot == std::string::npos ? std::string() : name.substr(0, dot);
}

std::string KeySpec::leaf() const {
  const auto dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

Schema::Schema(std::vector<Section> sections, std::vector<KeySpec> keys,
               std::vector<NamedQuantity> quantities)
    : sections_(std::move(sections)), keys_(std::move(keys)) {
  for (NamedQuantity& quantity : quantities) {
    KeySpec spec;
    spec.name = std::move(quantity.name);
    spec.unit = std::move(quantity.unit);
    quantities_.push_back(std::move(spec));
  }
  for (const KeySpec& key : keys_) {
    if (find_section(key.section()) == nullptr) {
      throw std::logic_error(fmt::format("schema key {} has no section", key.name));
    }
    if (key.fallback == Fallback::value && !key.default_value) {
      throw std::logic_error(fmt::format("schema key {} has no default", key.name));
    }
  }
}

const Section* Schema::find_section(std::string_view name) const {
  const auto it = std::find_if(sections_.begin(), sections_.end(),
                               [&](const Section& section) { return section.name == name; });
  return it == sections_.end() ? nullptr : &*it;
}

const KeySpec* Schema::find_key(std::string_view dotted_name) const {
  const auto it = std::find_if(keys_.begin(), keys_.end(),
                               [&](const KeySpec& key) { return key.name == dotted_name; });
  return it == keys_.end() ? nullptr : &*it;
}

std::vector<const KeySpec*> Schema::keys_of(std::string_view section) const {
  std::vector<const KeySpec*> result;
  for (const KeySpec& key : keys_) {
    if (key.section() == section) result.push_back(&key);
  }
  return result;
}

const KeySpec* Schema::unit_source(std::string_view name) const {
  const KeySpec* key = find_key(name);
  if (key != nullptr) return key->is_numeric() ? key : nullptr;
  const auto it = std::find_if(quantities_.begin(), quantities_.end(),
                               [&](const KeySpec& quantity) { return quantity.name == name; });
  return it == quantities_.end() ? nullptr : &*it;
}

std::string Schema::nearest(std::string_view name,
                            const std::vector<std::string>& candidates) const {
  std::vector<std::string> pool = candidates;
  if (pool.empty()) {
    for (const Section& section : sections_) pool.push_back(section.name);
    for (const KeySpec& key : keys_) pool.push_back(key.name);
  }
  return nearest_name(name, pool);
}

std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates) {
  // A third of the last name part's length, at least one edit: "laser.pwer" -> "laser.power",
  // but not "laser.pwer" -> "laser.speed".
  const std::size_t dot = name.rfind('.');
  const std::size_t leaf_length =
      dot == std::string_view::npos ? name.size() : name.size() - dot - 1;
  const std::size_t tolerance = std::max<std::size_t>(1, leaf_length / 3);
  const auto same_but_for_case = [&](const std::string& candidate) {
    return std::equal(name.begin(), name.end(), candidate.begin(), candidate.end(),
                      [](char a, char b) {
                        return std::tolower(static_cast<unsigned char>(a)) ==
                               std::tolower(static_cast<unsigned char>(b));
                      });
  };
  for (const std::string& candidate : candidates) {
    if (same_but_for_case(candidate)) return candidate;
  }
  std::string best;
  std::size_t best_distance = tolerance + 1;
  for (const std::string& candidate : candidates) {
    const std::size_t distance = edit_distance(name, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Optimal string alignment distance, three rolling rows.
  std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        current[j] = std::min(current[j], before[j - 2] + 1);
      }
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[b.size()];
}

}  // namespace dmls::config
