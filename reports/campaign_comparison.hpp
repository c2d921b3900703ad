#pragma once
// The comparison of two campaign stores beyond their inputs: the design side by side, the
// optimum of each (optimum.json's answer), and each response at the points both stores ran.

#include <vector>

#include "reports/campaign_files.hpp"
#include "reports/comparison.hpp"

namespace dmls::reports {

/// The design, optimum and shared-points sections of comparing store `first` (A) with `second`
/// (B). Throws ReportError when optimum.json or points.csv is malformed.
std::vector<ComparisonSection> campaign_sections(const CampaignFiles& first,
                                                 const CampaignFiles& second);

}  // namespace dmls::reports
