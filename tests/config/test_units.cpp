// Tests of the unit parser and converter (study/config/units.hpp).
//
// Every expected SI value below is written from physics knowledge (the definition of the unit),
// never from the output of the code under test.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "config/units.hpp"

namespace {

using dmls::config::quantity_to_si;
using dmls::config::split_quantity;
using dmls::config::UnitError;
using dmls::config::UnitSystem;

// Relative tolerance of a unit conversion: a scale factor and an offset in double precision.
constexpr double kRelative = 1e-12;

#define EXPECT_REL_NEAR(actual, expected, relative) \
  EXPECT_NEAR((actual), (expected), (relative)*std::abs(expected))

// UTF-8 spelled out byte by byte, so the test does not depend on the source file's encoding.
const std::string kMicroSign = "\xC2\xB5";   // U+00B5 MICRO SIGN
const std::string kDegreeSign = "\xC2\xB0";  // U+00B0 DEGREE SIGN

struct Case {
  std::string text;     // as a user writes it
  std::string si_unit;  // the unit of the key it is given for
  double expected;      // the value in si_unit, from the definition of the unit
};

void expect_conversions(const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    SCOPED_TRACE("\"" + c.text + "\" -> " + c.si_unit);
    double si = std::nan("");
    ASSERT_NO_THROW(si = quantity_to_si(c.text, c.si_unit));
    EXPECT_REL_NEAR(si, c.expected, kRelative);
  }
}

TEST(UnitsToSi, Power) {
  expect_conversions({
      {"300 W", "W", 300.0},
      {"250 mW", "W", 0.25},
      {"1.5 kW", "W", 1500.0},
  });
}

TEST(UnitsToSi, Length) {
  expect_conversions({
      {"2 m", "m", 2.0},
      {"0.1 mm", "m", 1e-4},
      {"30 um", "m", 30e-6},
      {"30 " + kMicroSign + "m", "m", 30e-6},
      {"45 micron", "m", 45e-6},
      {"1.8 cm", "m", 0.018},
  });
}

TEST(UnitsToSi, Speed) {
  expect_conversions({
      {"0.8 m/s", "m/s", 0.8},
      {"800 mm/s", "m/s", 0.8},
  });
}

TEST(UnitsToSi, AbsoluteTemperature) {
  // Affine units convert as absolute temperatures, not as temperature differences.
  expect_conversions({
      {"1700 K", "K", 1700.0},
      {"21 degC", "K", 294.15},
      {"0 degC", "K", 273.15},
      {"21 " + kDegreeSign + "C", "K", 294.15},
      {"32 degF", "K", 273.15},
      {"212 degF", "K", 373.15},
      {"-40 degF", "K", 233.15},  // -40 degF = -40 degC
  });
  // Absolute zero: the expected value is 0, so the tolerance is absolute.
  EXPECT_NEAR(quantity_to_si("-273.15 degC", "K"), 0.0, 1e-10);
  EXPECT_NEAR(quantity_to_si("-459.67 degF", "K"), 0.0, 1e-10);
}

TEST(UnitsToSi, Pressure) {
  expect_conversions({
      {"101325 Pa", "Pa", 101325.0},
      {"5 kPa", "Pa", 5e3},
      {"5 MPa", "Pa", 5e6},
      {"190 GPa", "Pa", 190e9},
  });
}

TEST(UnitsToSi, PoundsPerSquareInchAndTheDatasheetsMillionOfThem) {
  // A pound-force (0.45359237 kg under standard gravity, 9.80665 m/s^2) on a square inch
  // (0.0254 m on a side); "Msi" is a million of them, as American datasheets give a Young's
  // modulus (15-5 PH: 28.5 Msi, about 196.5 GPa).
  const double psi = 0.45359237 * 9.80665 / (0.0254 * 0.0254);
  expect_conversions({
      {"1 psi", "Pa", psi},
      {"28.5 Msi", "Pa", 28.5e6 * psi},
      {"28.5 Mpsi", "Pa", 28.5e6 * psi},
  });
  EXPECT_FALSE(UnitSystem::instance().convertible("Msi", "m"));
}

TEST(UnitsToSi, Density) {
  expect_conversions({
      {"7800 kg/m^3", "kg/m^3", 7800.0},
      {"7800 kg/m3", "kg/m^3", 7800.0},
      {"7.8 g/cm3", "kg/m^3", 7800.0},
      {"7.8 g/cm^3", "kg/m^3", 7800.0},
  });
}

TEST(UnitsToSi, Conductivity) {
  expect_conversions({
      {"22.6 W/(m.K)", "W/(m.K)", 22.6},
      {"22.6 W/m/K", "W/(m.K)", 22.6},
      {"22.6 W/(m K)", "W/(m.K)", 22.6},
  });
}

TEST(UnitsToSi, HeatCapacityAndLatentHeat) {
  expect_conversions({
      {"460 J/(kg.K)", "J/(kg.K)", 460.0},
      {"460 J/kg/K", "J/(kg.K)", 460.0},
      {"270 kJ/kg", "J/kg", 2.7e5},
  });
}

TEST(UnitsToSi, Time) {
  expect_conversions({
      {"0.05 s", "s", 0.05},
      {"2 ms", "s", 2e-3},
      {"0.5 us", "s", 5e-7},
      {"3 min", "s", 180.0},
  });
}

TEST(UnitsToSi, Acceleration) {
  expect_conversions({
      {"9.81 m/s^2", "m/s^2", 9.81},
      {"9.81 m/s2", "m/s^2", 9.81},
  });
}

TEST(UnitsToSi, Angle) {
  expect_conversions({
      {"180 deg", "rad", std::numbers::pi},
      {"90 deg", "rad", std::numbers::pi / 2},
      {"1.5 rad", "rad", 1.5},
  });
  // The reference model's layer rotation: 67 deg = 1.16937 rad (to the six digits given).
  EXPECT_NEAR(quantity_to_si("67 deg", "rad"), 1.16937, 1e-5);
}

TEST(UnitsToSi, DimensionlessPercent) {
  expect_conversions({
      {"50 %", "1", 0.5},
      {"4 %", "1", 0.04},
      {"100 %", "1", 1.0},
  });
}

TEST(UnitsToSi, EnergyDensity) {
  // 1 mm^3 = 1e-9 m^3, so 1 J/mm^3 = 1e9 J/m^3.
  expect_conversions({
      {"1 J/mm^3", "J/m^3", 1e9},
      {"65 J/mm^3", "J/m^3", 65e9},
  });
}

TEST(UnitsToSi, BareNumberIsTakenAsSi) {
  EXPECT_DOUBLE_EQ(quantity_to_si("300", "W"), 300.0);
  EXPECT_DOUBLE_EQ(quantity_to_si("1e-4", "m"), 1e-4);
  EXPECT_DOUBLE_EQ(quantity_to_si("294.15", "K"), 294.15);  // not read as degC
  EXPECT_DOUBLE_EQ(quantity_to_si("0.7", "1"), 0.7);
}

TEST(UnitsToSi, ToSiDirectly) {
  const UnitSystem& units = UnitSystem::instance();
  EXPECT_REL_NEAR(units.to_si(800.0, "mm/s", "m/s"), 0.8, kRelative);
  EXPECT_REL_NEAR(units.to_si(21.0, "degC", "K"), 294.15, kRelative);
  // Surrounding blanks are not part of the unit.
  EXPECT_REL_NEAR(units.to_si(5.0, "  MPa ", "Pa"), 5e6, kRelative);
}

TEST(UnitsRoundTrip, ValueToSiAndBack) {
  const UnitSystem& units = UnitSystem::instance();
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"mW", "W"},
      {"kW", "W"},
      {"mm", "m"},
      {"um", "m"},
      {kMicroSign + "m", "m"},
      {"micron", "m"},
      {"cm", "m"},
      {"mm/s", "m/s"},
      {"degC", "K"},
      {kDegreeSign + "C", "K"},
      {"degF", "K"},
      {"kPa", "Pa"},
      {"MPa", "Pa"},
      {"GPa", "Pa"},
      {"g/cm3", "kg/m^3"},
      {"g/cm^3", "kg/m^3"},
      {"kg/m3", "kg/m^3"},
      {"W/m/K", "W/(m.K)"},
      {"W/(m K)", "W/(m.K)"},
      {"J/kg/K", "J/(kg.K)"},
      {"kJ/kg", "J/kg"},
      {"ms", "s"},
      {"us", "s"},
      {"min", "s"},
      {"m/s2", "m/s^2"},
      {"deg", "rad"},
      {"%", "1"},
      {"J/mm^3", "J/m^3"},
  };
  for (const auto& [unit, si_unit] : pairs) {
    for (const double value : {-17.25, 0.3, 21.0, 1234.5678}) {
      SCOPED_TRACE(std::to_string(value) + " " + unit + " <-> " + si_unit);
      const double si = units.to_si(value, unit, si_unit);
      const double back = units.to_si(si, si_unit, unit);
      EXPECT_REL_NEAR(back, value, kRelative);
      EXPECT_REL_NEAR(units.from_si(si, unit, si_unit), value, kRelative);
    }
  }
}

TEST(UnitsShown, InTheUnitWrittenElseSiWithTheReadablePrefix) {
  using dmls::config::quantity_text;
  EXPECT_EQ(quantity_text(3e-5, "um", "m"), "30 um");
  EXPECT_EQ(quantity_text(0.8, "mm/s", "m/s"), "800 mm/s");
  EXPECT_EQ(quantity_text(1573.15, "degC", "K"), "1300 degC");
  EXPECT_EQ(quantity_text(0.5, "m", "m"), "0.5 m");  // as written, not 500 mm
  // Without a written unit: the plain SI units take a prefix, the others stay as they are.
  EXPECT_EQ(quantity_text(3e-5, "", "m"), "30 um");
  EXPECT_EQ(quantity_text(-1.5e3, "", "W"), "-1.5 kW");
  EXPECT_EQ(quantity_text(2e-3, "", "s"), "2 ms");
  EXPECT_EQ(quantity_text(5e6, "", "Pa"), "5 MPa");
  EXPECT_EQ(quantity_text(7.5, "", "m"), "7.5 m");
  EXPECT_EQ(quantity_text(3e-12, "", "m"), "0.003 nm");  // below the last prefix
  EXPECT_EQ(quantity_text(0.0, "", "m"), "0 m");
  EXPECT_EQ(quantity_text(1300.0, "", "K"), "1300 K");
  EXPECT_EQ(quantity_text(0.8, "", "m/s"), "800 mm/s");
  EXPECT_EQ(quantity_text(7.0, "", "m/s"), "7 m/s");      // no km/s
  EXPECT_EQ(quantity_text(2e-4, "", "m/s"), "0.2 mm/s");  // nor um/s
  EXPECT_EQ(quantity_text(1.2e4, "", "m/s"), "12000 m/s");
  EXPECT_EQ(quantity_text(120.0, "", "s"), "120 s");  // no ks
  EXPECT_EQ(quantity_text(1.0 / 1024, "", "W/(m.K)"), "0.000976562 W/(m.K)");
  EXPECT_EQ(quantity_text(0.35, "", "1"), "0.35");
  EXPECT_EQ(quantity_text(1.0 / 3.0, "", "1", 3), "0.333");
}

TEST(UnitsErrors, WrongDimension) {
  EXPECT_THROW(quantity_to_si("300 mm/s", "W"), UnitError);
  EXPECT_THROW(quantity_to_si("5 K", "m"), UnitError);
  EXPECT_THROW(quantity_to_si("1 m", "1"), UnitError);
  EXPECT_THROW(quantity_to_si("50 %", "m"), UnitError);
  EXPECT_THROW(quantity_to_si("7.8 g/cm3", "J/m^3"), UnitError);

  const UnitSystem& units = UnitSystem::instance();
  EXPECT_FALSE(units.convertible("mm/s", "W"));
  EXPECT_FALSE(units.convertible("K", "m"));
  EXPECT_FALSE(units.convertible("m", "1"));
  EXPECT_TRUE(units.convertible("mm/s", "m/s"));
  EXPECT_TRUE(units.convertible("degF", "K"));
  EXPECT_TRUE(units.convertible("%", "1"));
}

TEST(UnitsErrors, MessageNamesTheUnit) {
  try {
    quantity_to_si("300 mm/s", "W");
    FAIL() << "no UnitError";
  } catch (const UnitError& error) {
    EXPECT_NE(std::string(error.what()).find("mm/s"), std::string::npos) << error.what();
  }
  try {
    quantity_to_si("1 m", "1");
    FAIL() << "no UnitError";
  } catch (const UnitError& error) {
    EXPECT_NE(std::string(error.what()).find("pure number"), std::string::npos) << error.what();
  }
}

TEST(UnitsErrors, UnknownUnit) {
  EXPECT_THROW(quantity_to_si("3 blorps", "m"), UnitError);
  EXPECT_THROW(UnitSystem::instance().to_si(3.0, "blorps", "m"), UnitError);
  EXPECT_FALSE(UnitSystem::instance().convertible("blorps", "m"));
  try {
    quantity_to_si("3 blorps", "m");
    FAIL() << "no UnitError";
  } catch (const UnitError& error) {
    EXPECT_NE(std::string(error.what()).find("blorps"), std::string::npos) << error.what();
  }
}

TEST(UnitsErrors, UnknownSiUnitIsAProgrammingError) {
  // A schema that declares a unit UDUNITS does not know is a bug of the program, not of the input.
  EXPECT_THROW(UnitSystem::instance().to_si(1.0, "m", "blorps"), std::logic_error);
}

TEST(UnitsSplitQuantity, NumberAndUnit) {
  struct Split {
    std::string text;
    double number;
    std::string unit;
  };
  const std::vector<Split> cases = {
      {"300 W", 300.0, "W"},    {"300W", 300.0, "W"},        {"+5 K", 5.0, "K"},
      {"1e-3 m", 1e-3, "m"},    {"-2.5 degC", -2.5, "degC"}, {"7", 7.0, ""},
      {"  0.1mm  ", 0.1, "mm"}, {"800 mm/s", 800.0, "mm/s"}, {"22.6 W/(m K)", 22.6, "W/(m K)"},
  };
  for (const Split& c : cases) {
    SCOPED_TRACE("\"" + c.text + "\"");
    dmls::config::QuantityText split;
    ASSERT_NO_THROW(split = split_quantity(c.text));
    EXPECT_EQ(split.number, c.number);
    EXPECT_EQ(split.unit, c.unit);
  }
}

TEST(UnitsSplitQuantity, NotAQuantity) {
  for (const std::string text : {"abc", "", "   ", "W 300", "inf W", "nan", "-inf", "+"}) {
    SCOPED_TRACE("\"" + text + "\"");
    EXPECT_THROW(split_quantity(text), UnitError);
    EXPECT_THROW(quantity_to_si(text, "W"), UnitError);
  }
}

// A number has at most one sign: "+-5 K" is a typo, not -5 K.
TEST(UnitsSplitQuantity, DoubleSignIsNotANumber) {
  EXPECT_THROW(split_quantity("+-5 K"), UnitError);
  EXPECT_THROW(split_quantity("++5 K"), UnitError);
}

}  // namespace
