#pragma once
// How two input files differ, key by key: each file flattened to its dotted keys with the values
// as written ("100 W", not 100 in SI: the reports never convert units), then the keys whose
// values differ and the keys that one file sets and the other leaves to its default.

#include <optional>
#include <string>
#include <vector>

namespace dmls::reports {

/// One key an input file sets: its dotted name and its value as written.
struct InputKey {
  std::string name;
  std::string value;
};

/// Every key `toml_text` sets, in the order of the file. Tables give dotted names
/// ("laser.power"); entries of an array of tables are told apart by their `key` or `response`
/// when every entry has a different one ("design.factor[laser.power].min"), else by their place,
/// from 1 ("stage[2].type"). Strings are shown without their quotes, other values (numbers,
/// booleans, arrays) as TOML writes them. Throws ReportError naming `source` when the text is not
/// TOML.
std::vector<InputKey> input_keys(const std::string& toml_text, const std::string& source);

/// A key whose value differs between two files; nullopt on the side that does not set it.
struct KeyDifference {
  std::string name;
  std::optional<std::string> first;
  std::optional<std::string> second;
};

/// The keys of `first` and `second` whose values as written differ, and those only one sets: in
/// the order of `first`, then the keys only `second` sets in its order. "100 W" and "0.1 kW"
/// differ here (the comparison of the design's ranges, in SI, says whether they are equal).
std::vector<KeyDifference> input_differences(const std::vector<InputKey>& first,
                                             const std::vector<InputKey>& second);

}  // namespace dmls::reports
