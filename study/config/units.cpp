#include "units.hpp"

#include <fmt/format.h>
#include <udunits2.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <iterator>
#include <utility>

namespace dmls::config {

namespace {

struct UnitDeleter {
  void operator()(ut_unit* unit) const { ut_free(unit); }
};
using UnitPtr = std::unique_ptr<ut_unit, UnitDeleter>;

struct ConverterDeleter {
  void operator()(cv_converter* converter) const { cv_free(converter); }
};
using ConverterPtr = std::unique_ptr<cv_converter, ConverterDeleter>;

std::string trimmed(std::string_view text) {
  std::size_t begin = 0;
  std::size_t end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
  return std::string(text.substr(begin, end - begin));
}

}  // namespace

struct UnitSystem::Impl {
  ut_system* system = nullptr;

  UnitPtr parse(std::string_view text) const {
    const std::string unit = trimmed(text);
    return UnitPtr(ut_parse(system, unit.c_str(), UT_UTF8));
  }
};

UnitSystem::UnitSystem() : impl_(std::make_unique<Impl>()) {
  ut_set_error_message_handler(ut_ignore);
  impl_->system = ut_read_xml(nullptr);
  if (impl_->system == nullptr) {
    throw std::runtime_error(
        "cannot read the UDUNITS-2 unit database (install libudunits2-data or set "
        "UDUNITS2_XML_PATH)");
  }
  // UDUNITS knows "arc_degree" and the symbol °, but not the "deg" engineers type.
  UnitPtr degree = impl_->parse("arc_degree");
  if (degree) ut_map_symbol_to_unit("deg", UT_UTF8, degree.get());
  // Nor "Msi", the million psi in which American datasheets give a metal's Young's modulus
  // (15-5 PH: 28.5 Msi); UDUNITS reads "Mpsi" but not "Msi".
  UnitPtr million_psi = impl_->parse("1e6 psi");
  if (million_psi) ut_map_symbol_to_unit("Msi", UT_UTF8, million_psi.get());
}

UnitSystem::~UnitSystem() {
  if (impl_ && impl_->system != nullptr) ut_free_system(impl_->system);
}

const UnitSystem& UnitSystem::instance() {
  static const UnitSystem units;
  return units;
}

bool UnitSystem::convertible(std::string_view unit, std::string_view si_unit) const {
  UnitPtr from = impl_->parse(unit);
  UnitPtr to = impl_->parse(si_unit);
  return from && to && ut_are_convertible(from.get(), to.get()) != 0;
}

double UnitSystem::to_si(double value, std::string_view unit, std::string_view si_unit) const {
  return convert(value, unit, si_unit, true);
}

double UnitSystem::from_si(double value, std::string_view unit, std::string_view si_unit) const {
  return convert(value, unit, si_unit, false);
}

double UnitSystem::convert(double value, std::string_view unit, std::string_view si_unit,
                           bool to_si) const {
  UnitPtr other = impl_->parse(unit);
  if (!other) throw UnitError(fmt::format("unknown unit '{}'", trimmed(unit)));
  UnitPtr si = impl_->parse(si_unit);
  if (!si) throw std::logic_error(fmt::format("schema declares an unknown SI unit '{}'", si_unit));
  if (ut_are_convertible(other.get(), si.get()) == 0) {
    throw UnitError(
        si_unit == "1"
            ? fmt::format("unit '{}' has a dimension; expected a pure number", trimmed(unit))
            : fmt::format("unit '{}' has the wrong dimension; expected a unit "
                          "convertible to {}",
                          trimmed(unit), si_unit));
  }
  ConverterPtr converter(to_si ? ut_get_converter(other.get(), si.get())
                               : ut_get_converter(si.get(), other.get()));
  if (!converter) throw UnitError(fmt::format("cannot convert '{}' to {}", trimmed(unit), si_unit));
  return cv_convert_double(converter.get(), value);
}

QuantityText split_quantity(std::string_view text) {
  const std::string clean = trimmed(text);
  const char* begin = clean.data();
  const char* end = begin + clean.size();
  double number = 0.0;
  // from_chars rejects a leading '+', which users do write.
  const char* start = (begin != end && *begin == '+') ? begin + 1 : begin;
  const bool double_sign = start != begin && start != end && (*start == '-' || *start == '+');
  const auto [stop, status] = std::from_chars(start, end, number);
  if (double_sign || status != std::errc() || stop == start) {
    throw UnitError(
        fmt::format("'{}' is not a quantity (expected a number with an optional unit, "
                    "such as \"300 W\")",
                    clean));
  }
  if (!std::isfinite(number)) throw UnitError(fmt::format("'{}' is not a finite number", clean));
  return {number, trimmed(std::string_view(stop, static_cast<std::size_t>(end - stop)))};
}

double quantity_to_si(std::string_view text, std::string_view si_unit) {
  const QuantityText quantity = split_quantity(text);
  if (quantity.unit.empty()) return quantity.number;
  return UnitSystem::instance().to_si(quantity.number, quantity.unit, si_unit);
}

std::string quantity_text(double value, std::string_view unit, std::string_view si_unit,
                          int digits) {
  if (!unit.empty()) {
    return fmt::format("{:.{}g} {}", UnitSystem::instance().from_si(value, unit, si_unit), digits,
                       trimmed(unit));
  }
  if (si_unit == "1" || si_unit.empty()) return fmt::format("{:.{}g}", value, digits);
  // The plain SI units take the prefix that leaves 1 to 999 before them (30 um, not 3e-05 m),
  // among those their users write (no ks; mm/s, not km/s or um/s).
  struct Prefixed {
    std::string_view unit;
    double largest, smallest;
  };
  static constexpr Prefixed kPrefixed[] = {{"m", 1e9, 1e-9},  {"s", 1.0, 1e-9}, {"W", 1e9, 1e-9},
                                           {"J", 1e9, 1e-9},  {"N", 1e9, 1e-9}, {"Pa", 1e9, 1e-9},
                                           {"m/s", 1.0, 1e-3}};
  const auto* plain = std::find_if(std::begin(kPrefixed), std::end(kPrefixed),
                                   [&](const Prefixed& entry) { return entry.unit == si_unit; });
  if (plain == std::end(kPrefixed) || value == 0.0 || !std::isfinite(value)) {
    return fmt::format("{:.{}g} {}", value, digits, si_unit);
  }
  static constexpr std::pair<double, std::string_view> kPrefixes[] = {
      {1e9, "G"}, {1e6, "M"}, {1e3, "k"}, {1.0, ""}, {1e-3, "m"}, {1e-6, "u"}, {1e-9, "n"}};
  std::size_t k = 0;
  while (kPrefixes[k].first > plain->largest) ++k;
  while (kPrefixes[k].first > plain->smallest && std::abs(value) < kPrefixes[k].first) ++k;
  return fmt::format("{:.{}g} {}{}", value / kPrefixes[k].first, digits, kPrefixes[k].second,
                     si_unit);
}

}  // namespace dmls::config
