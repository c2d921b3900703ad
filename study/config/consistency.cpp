#include "consistency.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numeric>
#include <set>

namespace dmls::config {

namespace {

class Rules {
 public:
  explicit Rules(const Config& config) : config_(config) {}

  /// Reports `message` at `key` (or at `other` when only that one came from the file).
  void fail(const std::string& key, const std::string& other, std::string message) {
    const Setting* setting = config_.find(key);
    const Setting* alternative = other.empty() ? nullptr : config_.find(other);
    if ((setting == nullptr || setting->origin != Origin::file) && alternative != nullptr &&
        alternative->origin == Origin::file) {
      setting = alternative;
    }
    Location where{config_.source_file(), 0, 0};
    if (setting != nullptr && setting->origin == Origin::file) where = setting->where;
    problems_.push_back({where, setting ? setting->name : key, std::move(message)});
  }

  void require_below(const std::string& low, const std::string& high) {
    if (!config_.has_value(low) || !config_.has_value(high)) return;
    const double a = config_.real(low);
    const double b = config_.real(high);
    if (a < b) return;
    const std::string& unit = config_.find(high)->spec->unit;
    const std::string shown = unit == "1" ? "" : " " + unit;
    fail(high, low,
         fmt::format("{:.6g}{} must be larger than {} ({:.6g}{})", b, shown, low, a, shown));
  }

  void require_when(const std::string& selector, const std::string& word,
                    const std::vector<std::string>& keys) {
    if (config_.text(selector) != word) return;
    for (const std::string& key : keys) {
      if (!config_.has_value(key)) {
        fail(selector, "", fmt::format("'{}' needs {} to be set", word, key));
      }
    }
  }

  void powder() {
    require_when("powder.distribution", "normal", {"powder.diameter_sd"});
    require_when("powder.distribution", "lognormal", {"powder.log_sd"});
    require_when("powder.distribution", "table",
                 {"powder.table_diameters", "powder.table_mass_fractions"});
    require_below("powder.diameter_min", "powder.diameter_max");
    if (config_.text("powder.distribution") != "table" ||
        !config_.has_value("powder.table_diameters") ||
        !config_.has_value("powder.table_mass_fractions")) {
      return;
    }
    const auto& diameters = config_.real_list("powder.table_diameters");
    const auto& fractions = config_.real_list("powder.table_mass_fractions");
    if (diameters.size() != fractions.size()) {
      fail("powder.table_mass_fractions", "",
           fmt::format("has {} entries but powder.table_diameters has {}", fractions.size(),
                       diameters.size()));
    }
    const double sum = std::accumulate(fractions.begin(), fractions.end(), 0.0);
    if (std::abs(sum - 1.0) > 1e-6) {
      fail("powder.table_mass_fractions", "", fmt::format("sum to {:.8g}, not 1", sum));
    }
  }

  void bed_and_laser() {
    const double length = config_.real("bed.length");
    const double width = config_.real("bed.width");
    const double spot = config_.real("laser.spot_diameter");
    if (spot > std::min(length, width)) {
      fail("laser.spot_diameter", "bed.width",
           fmt::format("the spot ({:.6g} m) is larger than the bed ({:.6g} x {:.6g} m)", spot,
                       length, width));
    }
    const double margin = config_.real("laser.margin");
    if (2 * margin >= std::min(length, width)) {
      fail("laser.margin", "bed.width",
           fmt::format("a margin of {:.6g} m leaves no scan area on a {:.6g} x {:.6g} m bed",
                       margin, length, width));
    }
    require_below("bed.layer_thickness", "bed.height");
    const double layers = static_cast<double>(config_.integer("bed.layers"));
    if (layers * config_.real("bed.layer_thickness") > config_.real("bed.height") * (1 + 1e-12)) {
      fail("bed.layers", "bed.height",
           fmt::format("{} layers of {:.6g} m do not fit below the side walls ({:.6g} m high)",
                       layers, config_.real("bed.layer_thickness"), config_.real("bed.height")));
    }
  }

  void same_length(const std::string& first, const std::string& second) {
    if (config_.has_value(first) != config_.has_value(second)) {
      fail(config_.has_value(first) ? first : second, "",
           fmt::format("{} and {} go together", first, second));
      return;
    }
    if (!config_.has_value(first)) return;
    const auto& a = config_.real_list(first);
    const auto& b = config_.real_list(second);
    if (a.size() != b.size() || a.empty()) {
      fail(second, first, fmt::format("has {} entries but {} has {}", b.size(), first, a.size()));
    }
    for (std::size_t k = 1; k < a.size(); ++k) {
      if (!(a[k] > a[k - 1])) {
        fail(first, "", "temperatures must increase strictly");
        return;
      }
    }
  }

  /// A laser or hold stage needs powder: a deposit before it, or particles from powder.file.
  void stages() {
    if (config_.has_value("powder.file")) return;
    for (std::size_t i = 1; i <= config_.entries("stage"); ++i) {
      const std::string type = entry_key("stage", i, "type");
      if (!config_.has_value(type)) return;
      if (config_.text(type) == "deposit") return;
      if (config_.text(type) == "laser" || config_.text(type) == "hold") {
        fail(type, "",
             fmt::format("stage {} ({}) has no powder to work on: no deposit stage comes before "
                         "it and powder.file is not set",
                         i, config_.text(type)));
        return;
      }
    }
  }

  void design() {
    std::set<std::string> names;
    for (std::size_t i = 1; i <= config_.entries("design.factor"); ++i) {
      const std::string key = entry_key("design.factor", i, "key");
      require_below(entry_key("design.factor", i, "min"), entry_key("design.factor", i, "max"));
      if (!config_.has_value(key)) continue;
      if (!names.insert(config_.text(key)).second) {
        fail(key, "", fmt::format("'{}' is already a factor", config_.text(key)));
      }
      const bool log_scale = config_.text(entry_key("design.factor", i, "scale")) == "log";
      const std::string min = entry_key("design.factor", i, "min");
      if (log_scale && config_.has_value(min) && config_.real(min) <= 0) {
        fail(min, "", "a log-scale factor needs a positive lower bound");
      }
    }
    if (config_.text("design.method") == "list" && !config_.has_value("design.points")) {
      fail("design.method", "", "'list' needs design.points (a CSV file of points)");
    }
  }

  std::vector<Diagnostic> run() {
    require_below("material.solidus", "material.liquidus");
    require_below("material.liquidus", "material.boiling_point");
    powder();
    bed_and_laser();
    same_length("material.conductivity_table_temperatures", "material.conductivity_table_values");
    same_length("material.heat_capacity_table_temperatures", "material.heat_capacity_table_values");
    stages();
    if (config_.is_campaign()) design();
    return std::move(problems_);
  }

 private:
  const Config& config_;
  std::vector<Diagnostic> problems_;
};

}  // namespace

std::vector<Diagnostic> check_consistency(const Config& config) {
  return Rules(config).run();
}

}  // namespace dmls::config
