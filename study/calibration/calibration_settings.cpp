#include "calibration/calibration_settings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "campaign/responses.hpp"
#include "config/schema.hpp"

namespace dmls::calibration {

namespace {

using config::entry_key;

/// A ratio of a response at two settings has no unit ("1", as the schema writes pure numbers).
const std::string kRatioUnit = "1";

ProcessSetting setting_of(const std::string& text) {
  ProcessSetting s{config::parse_assignments(text, config::input_schema())};
  std::sort(s.values.begin(), s.values.end(),
            [](const config::Assignment& a, const config::Assignment& b) { return a.key < b.key; });
  return s;
}

/// `at` with the keys of `change` replaced (or added): the reference setting of a ratio.
ProcessSetting changed(const ProcessSetting& at, const ProcessSetting& change) {
  ProcessSetting s = at;
  for (const config::Assignment& a : change.values) {
    const auto it = std::find_if(s.values.begin(), s.values.end(),
                                 [&](const config::Assignment& b) { return b.key == a.key; });
    if (it != s.values.end()) {
      *it = a;
    } else {
      s.values.push_back(a);
    }
  }
  std::sort(s.values.begin(), s.values.end(),
            [](const config::Assignment& a, const config::Assignment& b) { return a.key < b.key; });
  return s;
}

Parameter parameter(const config::Config& c, std::size_t i) {
  const auto key = [&](const char* leaf) { return entry_key("calibration.parameter", i, leaf); };
  Parameter p;
  p.key = c.text(key("key"));
  p.unit = config::input_schema().find_key(p.key)->unit;
  p.prior.lower = c.real(key("min"));
  p.prior.upper = c.real(key("max"));
  const std::string& kind = c.text(key("prior"));
  if (kind == "normal") {
    p.prior.kind = optimizer::PriorKind::normal;
    p.prior.mean = c.real(key("prior_mean"));
    p.prior.sd = c.real(key("prior_sd"));
  } else if (kind == "lognormal") {
    p.prior.kind = optimizer::PriorKind::lognormal;
    p.prior.mean = std::log(c.real(key("prior_median")));
    p.prior.sd = c.real(key("prior_log_sd"));
  }
  return p;
}

Observation observation(const config::Config& c, std::size_t i) {
  const auto key = [&](const char* leaf) { return entry_key("calibration.observation", i, leaf); };
  Observation o;
  o.row = i;
  o.response = c.text(key("response"));
  o.at = setting_of(c.text(key("at")));
  if (const auto relative = c.optional_text(key("relative_to"))) {
    o.reference = changed(o.at, setting_of(*relative));
    o.unit = kRatioUnit;
    o.value = c.real(key("ratio"));
    o.uncertainty = c.real(key("ratio_uncertainty"));
  } else {
    o.unit = campaign::find_response(o.response)->unit;
    o.value = c.real(key("value"));
    o.uncertainty = c.real(key("uncertainty"));
  }
  o.held_out = c.flag(key("held_out"));
  o.source = c.optional_text(key("source")).value_or("");
  return o;
}

}  // namespace

bool ProcessSetting::operator==(const ProcessSetting& other) const {
  if (values.size() != other.values.size()) return false;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (values[k].key != other.values[k].key || values[k].value != other.values[k].value) {
      return false;
    }
  }
  return true;
}

std::string ProcessSetting::text() const {
  std::string out;
  for (const config::Assignment& a : values) {
    out += fmt::format("{}{} = {}", out.empty() ? "" : ", ", a.key, a.written);
  }
  return out;
}

std::string Observation::key() const {
  return fmt::format("calibration.observation[{}]", row);
}

CalibrationSettings read_calibration_settings(const config::Config& c,
                                              const std::string& file_stem) {
  CalibrationSettings s;
  s.name = c.optional_text("calibration.name").value_or(file_stem);
  s.samples = static_cast<int>(c.integer("calibration.samples"));
  s.replicates = static_cast<int>(c.integer("calibration.replicates"));
  s.seed = static_cast<unsigned long>(c.integer("calibration.seed"));
  s.chains = static_cast<int>(c.integer("calibration.chains"));
  s.posterior_samples = static_cast<int>(c.integer("calibration.posterior_samples"));
  s.verify = c.flag("calibration.verify");
  for (std::size_t i = 1; i <= c.entries("calibration.parameter"); ++i) {
    s.parameters.push_back(parameter(c, i));
  }
  for (std::size_t i = 1; i <= c.entries("calibration.observation"); ++i) {
    s.observations.push_back(observation(c, i));
  }
  return s;
}

}  // namespace dmls::calibration
