#pragma once
// Helpers of the config tests: an input parsed as if it were the file case.toml, and the
// problems a refused one reports.

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

#include "campaign/plan/study_schema.hpp"
#include "config/loader.hpp"

namespace dmls::config::testing {

inline Config parse(std::string_view text) {
  return parse_input(text, "case.toml", dmls::campaign::study_schema());
}

/// The problems parse() reports for `text`; fails the test when the input is accepted.
inline std::vector<Diagnostic> problems_of(std::string_view text) {
  try {
    parse(text);
  } catch (const InputError& rejected) {
    return rejected.diagnostics();
  }
  ADD_FAILURE() << "input was accepted:\n" << text;
  return {};
}

}  // namespace dmls::config::testing
