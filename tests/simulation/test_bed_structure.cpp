// The bed's structure on lattices whose packing, contacts and surface are known exactly.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "simulation/bed_structure.hpp"

namespace {

using dmls::engine::BedSpec;
using dmls::engine::Particles;
using dmls::simulation::bed_structure;
using dmls::simulation::BedStructure;

/// A 10 x 8 bed of unit diameters: the interior (less one diameter along each side wall) holds
/// the 8 x 6 columns whose centres lie at 1.5 ... 8.5 and 1.5 ... 6.5.
BedSpec unit_bed() {
  BedSpec bed;
  bed.length = 10.0;
  bed.width = 8.0;
  return bed;
}

/// Simple cubic layers of touching unit spheres, centres at z = 0.5, 1.5, ...; `raised` lifts
/// every other column along x of the top layer by that height.
Particles cubic_layers(int layers, double raised = 0.0) {
  Particles p;
  for (int k = 0; k < layers; ++k) {
    for (int j = 0; j < 8; ++j) {
      for (int i = 0; i < 10; ++i) {
        const double lift = (k == layers - 1 && i % 2 == 0) ? raised : 0.0;
        p.add({.position = {0.5 + i, 0.5 + j, 0.5 + k + lift}, .radius = 0.5, .density = 1.0});
      }
    }
  }
  return p;
}

TEST(BedStructure, ASimpleCubicLayerPacksAtPiOverSixWithFourContacts) {
  const BedStructure s = bed_structure(cubic_layers(1), unit_bed(), 1.0).value();
  EXPECT_EQ(s.particles, 80u);
  EXPECT_NEAR(s.solid_fraction, std::numbers::pi / 6.0, 1e-14);
  EXPECT_DOUBLE_EQ(s.coordination_number, 4.0);
  EXPECT_NEAR(s.surface_roughness, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(s.mean_surface_height, 1.0);
}

TEST(BedStructure, TheSlabCountsTheCapsOfSpheresItCuts) {
  // Two layers: a slab to z = 1 only touches the upper spheres; to z = 1.5 it holds their lower
  // halves, and the packing is pi/6 either way. Each interior sphere touches 4 + 1 others.
  const Particles p = cubic_layers(2);
  EXPECT_NEAR(bed_structure(p, unit_bed(), 1.0).value().solid_fraction, std::numbers::pi / 6.0,
              1e-14);
  // Counting whole spheres by their centres would give 2 pi / 9 here.
  const BedStructure half = bed_structure(p, unit_bed(), 1.5).value();
  EXPECT_NEAR(half.solid_fraction, std::numbers::pi / 6.0, 1e-14);
  EXPECT_DOUBLE_EQ(half.coordination_number, 5.0);
  EXPECT_DOUBLE_EQ(half.mean_surface_height, 2.0);
}

TEST(BedStructure, AlternateColumnsRaisedByHMakeARoughnessOfHalfH) {
  const BedStructure s = bed_structure(cubic_layers(1, 0.25), unit_bed(), 1.0).value();
  EXPECT_NEAR(s.surface_roughness, 0.125, 1e-15);
  EXPECT_NEAR(s.mean_surface_height, 1.125, 1e-15);
}

TEST(BedStructure, PercentilesAreTheSmallestDiametersThatShareDoesNotExceed) {
  Particles p;
  for (int d = 10; d >= 1; --d)
    p.add({.position = {25.0, 25.0, 0.5 * d}, .radius = 0.5 * d, .density = 1.0});
  BedSpec bed;
  bed.length = 50.0;
  bed.width = 50.0;
  const BedStructure s = bed_structure(p, bed, 10.0).value();
  EXPECT_DOUBLE_EQ(s.mean_diameter, 5.5);
  EXPECT_DOUBLE_EQ(s.d10, 1.0);
  EXPECT_DOUBLE_EQ(s.d50, 5.0);
  EXPECT_DOUBLE_EQ(s.d90, 9.0);
}

TEST(BedStructure, ABedWithoutAnInteriorHasNoStructure) {
  // 1.9 diameters wide: the bands along the side walls leave nothing between them.
  BedSpec narrow = unit_bed();
  narrow.width = 1.9;
  EXPECT_FALSE(bed_structure(cubic_layers(1), narrow, 1.0).has_value());
}

TEST(BedStructure, AnEmptyBedIsRefused) {
  EXPECT_THROW(bed_structure(Particles{}, unit_bed(), 1.0), std::invalid_argument);
}

}  // namespace
