#include "campaign/plan/response_selection.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "campaign/plan/responses.hpp"
#include "config/name_list.hpp"

namespace dmls::campaign {

namespace {

std::string miss(const ResponseThreshold& t, double value) {
  const std::string& name = responses()[t.response].name;
  if (std::isnan(value)) return fmt::format("{} is not available", name);
  if (t.min && value < *t.min) return fmt::format("{} {:.6g} < {:.6g}", name, value, *t.min);
  if (t.max && value > *t.max) return fmt::format("{} {:.6g} > {:.6g}", name, value, *t.max);
  return "";
}

}  // namespace

ResponseSelection ResponseSelection::from_config(const config::Config& config) {
  ResponseSelection selection;
  if (const auto names = config.optional_text("campaign.responses")) {
    for (const std::string& name : config::name_list(*names)) {
      selection.kept_.push_back(response_index(name));
    }
    std::sort(selection.kept_.begin(), selection.kept_.end());
    selection.kept_.erase(std::unique(selection.kept_.begin(), selection.kept_.end()),
                          selection.kept_.end());
  } else {
    for (std::size_t k = 0; k < responses().size(); ++k) selection.kept_.push_back(k);
  }
  for (std::size_t i = 1; i <= config.entries("campaign.threshold"); ++i) {
    const auto key = [&](const char* leaf) {
      return config::entry_key("campaign.threshold", i, leaf);
    };
    selection.thresholds_.push_back({response_index(config.text(key("response"))),
                                     config.optional_real(key("min")),
                                     config.optional_real(key("max"))});
  }
  return selection;
}

std::string ResponseSelection::misses(const std::vector<double>& responses) const {
  std::string all;
  for (const ResponseThreshold& t : thresholds_) {
    const double value = t.response < responses.size() ? responses[t.response] : NAN;
    const std::string one = miss(t, value);
    if (one.empty()) continue;
    all += (all.empty() ? "" : "; ") + one;
  }
  return all;
}

}  // namespace dmls::campaign
