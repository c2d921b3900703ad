#include "config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "units.hpp"

namespace dmls::config {

std::string entry_key(std::string_view array, std::size_t index, std::string_view leaf) {
  return fmt::format("{}[{}].{}", array, index, leaf);
}

Config::Config(std::string source_file, std::vector<Setting> settings, const Schema& schema)
    : source_file_(std::move(source_file)), settings_(std::move(settings)), schema_(&schema) {}

const Setting* Config::find(std::string_view name) const {
  const auto it = std::find_if(settings_.begin(), settings_.end(),
                               [&](const Setting& setting) { return setting.name == name; });
  return it == settings_.end() ? nullptr : &*it;
}

std::string Config::shown(std::string_view name, double value, int digits) const {
  const Setting* setting = find(name);
  if (setting == nullptr) throw std::logic_error(fmt::format("no input key '{}'", name));
  const std::string unit = setting->written.empty() ? "" : split_quantity(setting->written).unit;
  return quantity_text(value, unit, setting->unit, digits);
}

bool Config::has_value(std::string_view name) const {
  const Setting* setting = find(name);
  return setting != nullptr && setting->value.has_value();
}

const Setting& Config::at(std::string_view name) const {
  const Setting* setting = find(name);
  if (setting == nullptr) throw std::out_of_range(fmt::format("no input key {}", name));
  return *setting;
}

template <typename T>
const T& Config::get(std::string_view name) const {
  const Setting& setting = at(name);
  if (!setting.value) throw std::out_of_range(fmt::format("input key {} is not set", name));
  const T* value = std::get_if<T>(&*setting.value);
  if (value == nullptr) throw std::logic_error(fmt::format("input key {} has another type", name));
  return *value;
}

double Config::real(std::string_view name) const {
  return get<double>(name);
}

std::optional<double> Config::optional_real(std::string_view name) const {
  if (!has_value(name)) return std::nullopt;
  return real(name);
}

std::int64_t Config::integer(std::string_view name) const {
  return get<std::int64_t>(name);
}
bool Config::flag(std::string_view name) const {
  return get<bool>(name);
}
const std::string& Config::text(std::string_view name) const {
  return get<std::string>(name);
}

std::optional<std::string> Config::optional_text(std::string_view name) const {
  if (!has_value(name)) return std::nullopt;
  return text(name);
}

const std::vector<double>& Config::real_list(std::string_view name) const {
  return get<std::vector<double>>(name);
}

const std::vector<std::string>& Config::word_list(std::string_view name) const {
  return get<std::vector<std::string>>(name);
}

std::size_t Config::entries(std::string_view array) const {
  const std::string prefix = fmt::format("{}[", array);
  std::size_t count = 0;
  for (const Setting& setting : settings_) {
    if (!setting.name.starts_with(prefix)) continue;
    const std::size_t close = setting.name.find(']', prefix.size());
    count = std::max<std::size_t>(count, std::stoul(setting.name.substr(prefix.size(), close)));
  }
  return count;
}

bool Config::is_campaign() const {
  return find("campaign.seed") != nullptr;
}

bool Config::is_calibration() const {
  return find("calibration.samples") != nullptr;
}

void Config::set(std::string_view name, double value, Origin origin) {
  const auto it = std::find_if(settings_.begin(), settings_.end(),
                               [&](const Setting& setting) { return setting.name == name; });
  const Location whole_file{source_file_, 0, 0};
  if (it == settings_.end() || !it->spec->is_numeric()) {
    throw InputError(whole_file, std::string(name), "is not a numeric input key");
  }
  if (!std::isfinite(value) || !it->spec->range.contains(value)) {
    throw InputError(whole_file, std::string(name),
                     fmt::format("{:.10g} {} is outside the allowed range {}", value,
                                 it->spec->unit, it->spec->range.describe()));
  }
  if (it->spec->kind == Kind::integer) {
    if (value != std::round(value)) {
      throw InputError(whole_file, std::string(name),
                       fmt::format("{} is not a whole number", value));
    }
    it->value = static_cast<std::int64_t>(value);
  } else {
    it->value = value;
  }
  it->origin = origin;
  it->written.clear();
}

Diagnostic diagnostic_at(const Config& c, const std::string& key, const std::string& message) {
  const Setting* s = c.find(key);
  Location where{c.source_file(), 0, 0};
  if (s != nullptr && s->origin == Origin::file) where = s->where;
  return {where, key, message};
}

void reject_at(const Config& c, const std::string& key, const std::string& message) {
  throw InputError({diagnostic_at(c, key, message)});
}

}  // namespace dmls::config
