#include "analysis_files.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "reports/campaign_files.hpp"

namespace dmls::reports {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::optional<double> number_or_null(const json& value) {
  if (value.is_null()) return std::nullopt;
  return value.get<double>();
}

std::string kriging_details(const json& model) {
  const json& kriging = model.at("kriging");
  const json& factors = model.at("factors");
  const json& lengths = kriging.at("length_scales");
  std::string scales;
  for (std::size_t j = 0; j < lengths.size(); ++j) {
    scales += fmt::format("{}{} {:.3g}", scales.empty() ? "" : ", ",
                          factors.at(j).at("name").get<std::string>(), lengths[j].get<double>());
  }
  return fmt::format("length-scales on the unit cube: {}; nugget {:.3g}", scales,
                     kriging.at("nugget").get<double>());
}

std::string polynomial_details(const json& model) {
  const json& statistics = model.at("statistics");
  return fmt::format("{} coefficients; R² {:.4g}, adjusted R² {:.4g}",
                     model.at("coefficients").size(), statistics.at("r2").get<double>(),
                     statistics.at("adjusted_r2").get<double>());
}

FittedResponse fitted_response(const json& entry) {
  const json& model = entry.at("surrogate");
  FittedResponse r;
  r.name = entry.at("name");
  r.unit = entry.at("unit");
  r.model = model.at("name");
  r.points = model.at("training").at("y").size();
  r.loo_rmse = number_or_null(model.at("loo").at("rmse"));
  r.loo_q2 = number_or_null(model.at("loo").at("q2"));
  if (model.contains("kriging")) {
    r.details = kriging_details(model);
  } else if (model.contains("statistics")) {
    r.details = polynomial_details(model);
  }
  for (const json& c : entry.at("selection")) {
    r.candidates.push_back({c.at("model"), number_or_null(c.at("loo_rmse")), c.at("failure")});
  }
  if (entry.contains("range")) {
    r.minimum = number_or_null(entry.at("range").at(0));
    r.maximum = number_or_null(entry.at("range").at(1));
  }
  if (entry.contains("noise")) {
    const json& noise = entry.at("noise");
    r.noise_sd = number_or_null(noise.at("noise_sd"));
    r.signal_sd = number_or_null(noise.at("signal_sd"));
    r.distinguishable = noise.at("distinguishable").get<bool>();
    if (noise.contains("anova")) r.anova_p = number_or_null(noise.at("anova").at("p_value"));
  }
  return r;
}

SurrogateRecords surrogate_records(const json& file) {
  if (file.value("format", std::string()) != "dmls-campaign-surrogates") {
    throw std::invalid_argument("its format is not \"dmls-campaign-surrogates\"");
  }
  SurrogateRecords records;
  for (const json& entry : file.at("responses"))
    records.responses.push_back(fitted_response(entry));
  for (const json& s : file.at("skipped"))
    records.skipped.push_back({s.at("name"), s.at("reason")});
  return records;
}

Verification verification(const json& record) {
  Verification v;
  v.id = record.at("id");
  v.status = record.at("status");
  v.error = record.value("error", std::string());
  const json comparison = record.value("comparison", json::object());
  for (const auto& [name, c] : comparison.items()) {
    v.responses.push_back({name, c.at("predicted"), c.at("sd"), number_or_null(c.at("simulated")),
                           number_or_null(c.at("standardised"))});
  }
  const json constraints = record.value("constraints", json::array());
  for (const json& c : constraints) {
    v.constraints.push_back({c.at("response"), number_or_null(c.at("simulated")),
                             number_or_null(c.at("min")), number_or_null(c.at("max")),
                             c.at("satisfied")});
  }
  return v;
}

OptimumRecord optimum_record(const json& file) {
  OptimumRecord o;
  o.objective = file.at("objective_response").at("name");
  o.sense = file.at("objective_response").at("sense");
  o.objective_value = file.at("objective");
  o.feasible = file.at("feasible");
  for (const auto& [key, value] : file.at("point").items()) o.point.emplace_back(key, value);
  for (const json& v : file.at("variables")) {
    o.variables.push_back({v.at("name"), v.at("value"), v.at("bound")});
  }
  for (const json& c : file.at("constraints")) {
    o.constraints.push_back({c.at("name"), c.value("response", c.at("name").get<std::string>()),
                             c.value("unit", std::string()), c.at("value"), c.at("relation"),
                             c.at("limit"), c.at("satisfied"), c.at("active")});
  }
  for (const auto& [name, p] : file.at("predicted").items()) {
    o.predicted.push_back({name, p.at("unit"), p.at("mean"), p.at("sd")});
  }
  if (file.contains("verification")) o.verification = verification(file.at("verification"));
  if (file.contains("trade_off")) {
    const json& t = file.at("trade_off");
    o.trade_off = TradeOffRecord{t.at("response"), t.at("unit"), t.at("sense"), t.at("at_optimum")};
  }
  return o;
}

}  // namespace

std::optional<SurrogateRecords> read_surrogate_records(const fs::path& directory) {
  return read_record<SurrogateRecords>(directory / "surrogate.json", surrogate_records);
}

std::optional<OptimumRecord> read_optimum_record(const fs::path& directory) {
  return read_record<OptimumRecord>(directory / "optimum.json", optimum_record);
}

}  // namespace dmls::reports
