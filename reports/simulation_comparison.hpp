#pragma once
// The comparison of two simulations beyond their inputs: summary.json's headline numbers side by
// side (temperatures, particle counts, the energy balance, the time taken) and the warnings.

#include <vector>

#include "reports/comparison.hpp"
#include "reports/simulation_files.hpp"

namespace dmls::reports {

/// The sections of comparing the summary `first` (A) with `second` (B).
std::vector<ComparisonSection> simulation_sections(const SimulationSummary& first,
                                                   const SimulationSummary& second);

}  // namespace dmls::reports
