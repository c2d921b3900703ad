#include "input_differences.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <tuple>

#include "reports/report_error.hpp"

namespace dmls::reports {

namespace {

/// A key with where it stands in the file, to give the keys back in the file's order (toml++'s
/// tables are sorted by name).
struct PlacedKey {
  InputKey key;
  toml::source_position position;
};

/// A value as a person wrote it: numbers in their shortest exact form (0.35, not toml++'s
/// 0.34999999999999998), strings without quotes at the top and with them inside arrays.
std::string as_written(const toml::node& value, bool quoted = false) {
  if (const auto* text = value.as_string()) {
    return quoted ? fmt::format("\"{}\"", text->get()) : text->get();
  }
  if (const auto* number = value.as_floating_point()) return fmt::format("{}", number->get());
  if (const auto* number = value.as_integer()) return fmt::format("{}", number->get());
  if (const auto* flag = value.as_boolean()) return flag->get() ? "true" : "false";
  if (const auto* array = value.as_array()) {
    std::string text;
    for (const toml::node& element : *array) {
      text += (text.empty() ? "" : ", ") + as_written(element, true);
    }
    return "[" + text + "]";
  }
  std::ostringstream out;  // dates, times and inline tables within arrays, as TOML writes them
  value.visit([&out](const auto& v) { out << v; });
  return out.str();
}

/// The entries' names within an array of tables: each entry's `key` or `response`, when every
/// entry has one and no two share it; else their places from 1.
std::vector<std::string> entry_names(const toml::array& entries) {
  for (const char* identity : {"key", "response"}) {
    std::vector<std::string> names;
    for (const toml::node& entry : entries) {
      const auto name =
          entry.as_table() ? (*entry.as_table())[identity].value<std::string>() : std::nullopt;
      if (!name) break;
      names.push_back(*name);
    }
    const std::set<std::string> distinct(names.begin(), names.end());
    if (names.size() == entries.size() && distinct.size() == names.size()) return names;
  }
  std::vector<std::string> places;
  for (std::size_t i = 1; i <= entries.size(); ++i) places.push_back(std::to_string(i));
  return places;
}

void flatten(const toml::table& table, const std::string& prefix, std::vector<PlacedKey>& keys) {
  for (const auto& [name, node] : table) {
    const std::string dotted = prefix + std::string(name.str());
    if (const auto* inner = node.as_table()) {
      flatten(*inner, dotted + ".", keys);
    } else if (const auto* array = node.as_array(); array && array->is_array_of_tables()) {
      const std::vector<std::string> names = entry_names(*array);
      for (std::size_t i = 0; i < array->size(); ++i) {
        flatten(*(*array)[i].as_table(), fmt::format("{}[{}].", dotted, names[i]), keys);
      }
    } else {
      keys.push_back({{dotted, as_written(node)}, node.source().begin});
    }
  }
}

}  // namespace

std::vector<InputKey> input_keys(const std::string& toml_text, const std::string& source) {
  toml::table table;
  try {
    table = toml::parse(toml_text, source);
  } catch (const toml::parse_error& error) {
    throw ReportError(fmt::format("{}: not TOML: {}", source, error.description()));
  }
  std::vector<PlacedKey> placed;
  flatten(table, "", placed);
  std::stable_sort(placed.begin(), placed.end(), [](const PlacedKey& a, const PlacedKey& b) {
    return std::tie(a.position.line, a.position.column) <
           std::tie(b.position.line, b.position.column);
  });
  std::vector<InputKey> keys;
  for (PlacedKey& p : placed) keys.push_back(std::move(p.key));
  return keys;
}

std::vector<KeyDifference> input_differences(const std::vector<InputKey>& first,
                                             const std::vector<InputKey>& second) {
  const auto find = [](const std::vector<InputKey>& keys, const std::string& name) {
    return std::find_if(keys.begin(), keys.end(),
                        [&name](const InputKey& k) { return k.name == name; });
  };
  std::vector<KeyDifference> differences;
  for (const InputKey& key : first) {
    const auto other = find(second, key.name);
    if (other == second.end()) {
      differences.push_back({key.name, key.value, std::nullopt});
    } else if (other->value != key.value) {
      differences.push_back({key.name, key.value, other->value});
    }
  }
  for (const InputKey& key : second) {
    if (find(first, key.name) == first.end()) {
      differences.push_back({key.name, std::nullopt, key.value});
    }
  }
  return differences;
}

}  // namespace dmls::reports
