#pragma once
// Physical units of input quantities.
//
// Input values may carry units ("300 W", "800 mm/s", "21 degC", "7.8 g/cm3"). UnitSystem parses a
// unit string with UDUNITS-2 (Unidata's unit library, packaged by Debian), checks that it has the
// dimension the key expects and converts the value to SI. Affine units (degC, degF) are converted
// as absolute temperatures. One UnitSystem holds the parsed unit database; it is immutable after
// construction, so one instance may be shared by readers.

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dmls::config {

/// A unit string that cannot be parsed or that has the wrong dimension. what() is a complete
/// sentence meant for the user (without file location, which the caller adds).
class UnitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class UnitSystem {
 public:
  /// Loads the UDUNITS-2 database (UDUNITS2_XML_PATH or the system default) and adds the short
  /// aliases users of this field type ("deg" for the arc degree). Throws std::runtime_error when
  /// the database cannot be read.
  UnitSystem();
  ~UnitSystem();
  UnitSystem(const UnitSystem&) = delete;
  UnitSystem& operator=(const UnitSystem&) = delete;

  /// The process-wide instance; constructed on first use.
  static const UnitSystem& instance();

  /// Converts `value` given in `unit` to the SI unit `si_unit` ("m/s", "W/(m.K)", "1" for a pure
  /// number). Throws UnitError when `unit` is unknown or not of the dimension of `si_unit`.
  double to_si(double value, std::string_view unit, std::string_view si_unit) const;

  /// Converts `value` in the SI unit `si_unit` to `unit`: the inverse of to_si, for showing a
  /// value in the unit the user wrote. Throws UnitError as to_si does.
  double from_si(double value, std::string_view unit, std::string_view si_unit) const;

  /// True when `unit` parses and has the dimension of `si_unit`.
  bool convertible(std::string_view unit, std::string_view si_unit) const;

 private:
  double convert(double value, std::string_view unit, std::string_view si_unit, bool to_si) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A number with an optional unit, as written in an input string: "300 W", "0.1mm", "-5 degC".
struct QuantityText {
  double number = 0.0;
  std::string unit;  ///< empty when the text is a bare number
};

/// Splits "300 W" into 300 and "W". Throws UnitError when the text does not start with a number.
QuantityText split_quantity(std::string_view text);

/// Parses a quantity string and converts it to SI; a bare number is taken as SI already.
double quantity_to_si(std::string_view text, std::string_view si_unit);

/// An SI value as a message shows it: in `unit` when one is given (the unit the user wrote the
/// key in: "100 um"), else in `si_unit`, the plain SI units (m, s, W, J, N, Pa, m/s) with the
/// prefix that leaves 1 to 999 before them ("30 um", not "3e-05 m"), among those their users
/// write ("120 s", "7 m/s", "0.2 mm/s"); `digits` significant digits.
std::string quantity_text(double value, std::string_view unit, std::string_view si_unit,
                          int digits = 6);

}  // namespace dmls::config
