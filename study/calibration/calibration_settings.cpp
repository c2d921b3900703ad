#include "calibration/calibration_settings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>
#include <stdexcept>

#include "campaign/plan/responses.hpp"
#include "campaign/plan/study_schema.hpp"
#include "config/input_file.hpp"
#include "config/schema.hpp"
#include "config/units.hpp"
#include "csv/csv_reader.hpp"

namespace dmls::calibration {

namespace {

using config::entry_key;

/// A ratio of a response at two settings has no unit ("1", as the schema writes pure numbers).
const std::string kRatioUnit = "1";

/// Settings are kept sorted by key, so that equal settings compare equal however written.
void sort_by_key(ProcessSetting& s) {
  std::sort(s.values.begin(), s.values.end(),
            [](const config::Assignment& a, const config::Assignment& b) { return a.key < b.key; });
}

ProcessSetting setting_of(const std::string& text) {
  ProcessSetting s{config::parse_assignments(text, campaign::study_schema())};
  sort_by_key(s);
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
  sort_by_key(s);
  return s;
}

Parameter parameter(const config::Config& c, std::size_t i) {
  const auto key = [&](const char* leaf) { return entry_key("calibration.parameter", i, leaf); };
  Parameter p;
  p.key = c.text(key("key"));
  p.unit = campaign::study_schema().find_key(p.key)->unit;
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
  o.origin = fmt::format("calibration.observation[{}]", i);
  return o;
}

/// One row of calibration.observations_file, checked as the loader checks an inline row.
Observation file_row(const csv::CsvFile& table, std::size_t r,
                     const std::set<std::string>& parameters) {
  const auto cell = [&](const char* column) {
    return table.has_column(column) ? table.text(r, column) : std::string();
  };
  Observation o;
  o.response = cell("response");
  const campaign::Response* response = campaign::find_response(o.response);
  if (response == nullptr) {
    throw std::invalid_argument(fmt::format("'{}' is not a response", o.response));
  }
  o.at = setting_of(cell("at"));
  const bool ratio = !cell("relative_to").empty();
  if (ratio) o.reference = changed(o.at, setting_of(cell("relative_to")));
  for (const ProcessSetting* s : {&o.at, o.reference ? &*o.reference : nullptr}) {
    if (s == nullptr) continue;
    for (const config::Assignment& a : s->values) {
      if (parameters.count(a.key)) {
        throw std::invalid_argument(
            fmt::format("{} is a parameter being fitted; a setting cannot fix it", a.key));
      }
    }
  }
  o.unit = ratio ? kRatioUnit : response->unit;
  const auto quantity = [&](const char* column) {
    const std::string text = cell(column);
    if (text.empty()) {
      throw std::invalid_argument(fmt::format(
          "{} needs a {}", ratio ? "a ratio row (relative_to)" : "a value row", column));
    }
    try {
      return config::quantity_to_si(text, o.unit);
    } catch (const std::exception& problem) {
      throw std::invalid_argument(fmt::format("{} '{}': {}", column, text, problem.what()));
    }
  };
  o.value = quantity(ratio ? "ratio" : "value");
  o.uncertainty = quantity(ratio ? "ratio_uncertainty" : "uncertainty");
  if (!(o.uncertainty > 0.0) || !std::isfinite(o.value)) {
    throw std::invalid_argument("the value must be finite and its uncertainty positive");
  }
  const std::string held = cell("held_out");
  if (held != "" && held != "true" && held != "false" && held != "1" && held != "0") {
    throw std::invalid_argument(fmt::format("held_out '{}' is not true or false", held));
  }
  o.held_out = held == "true" || held == "1";
  o.source = cell("source");
  return o;
}

void read_observation_file(const config::Config& c, CalibrationSettings& s) {
  const auto file = c.optional_text("calibration.observations_file");
  if (!file) return;
  const auto refuse = [&](const std::string& message) {
    throw config::InputError({config::diagnostic_at(c, "calibration.observations_file", message)});
  };
  std::optional<csv::CsvFile> table;
  try {
    table = csv::CsvFile::parse(
        config::read_bounded(*file, config::kMaximumDataBytes,
                             config::diagnostic_at(c, "calibration.observations_file", "").where,
                             "calibration.observations_file"),
        *file);
  } catch (const config::InputError&) {
    throw;
  } catch (const std::exception& unreadable) {
    refuse(unreadable.what());
  }
  std::set<std::string> parameters;
  for (const Parameter& p : s.parameters) parameters.insert(p.key);
  for (std::size_t r = 0; r < table->rows(); ++r) {
    const std::string where =
        fmt::format("{}:{}", std::filesystem::path(*file).filename().string(), r + 2);
    try {
      Observation o = file_row(*table, r, parameters);
      o.row = s.observations.size() + 1;
      o.origin = where;
      s.observations.push_back(std::move(o));
    } catch (const std::invalid_argument& wrong) {
      refuse(fmt::format("{}: {}", where, wrong.what()));
    }
  }
  if (table->rows() == 0) refuse(fmt::format("{} holds no rows", *file));
  if (std::none_of(s.observations.begin(), s.observations.end(),
                   [](const Observation& o) { return !o.held_out; })) {
    refuse("every observation is held out: nothing is left to fit the parameters to");
  }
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
  read_observation_file(c, s);
  return s;
}

}  // namespace dmls::calibration
