#pragma once
// Where the heat of a thermal simulation went, in joules since the ledger was opened.
//
// Every joule that enters or leaves the particles passes through one of these entries, so the
// change of the particles' enthalpy must equal absorbed + imposed - lost_to_walls - radiated;
// `imbalance` is what is left over (round-off when the books are right).

namespace dmls::engine {

struct HeatLedger {
  double absorbed = 0.0;       ///< from a surface beam
  double imposed = 0.0;        ///< to impose a prescribed temperature (the Rosenthal field)
  double lost_to_walls = 0.0;  ///< to fixed-temperature walls (negative: gained from them)
  double radiated = 0.0;       ///< from the exposed surface
  double stored = 0.0;         ///< increase of the particles' enthalpy

  double imbalance() const { return stored - (absorbed + imposed - lost_to_walls - radiated); }
  HeatLedger& operator+=(const HeatLedger& o) {
    absorbed += o.absorbed;
    imposed += o.imposed;
    lost_to_walls += o.lost_to_walls;
    radiated += o.radiated;
    stored += o.stored;
    return *this;
  }
};

}  // namespace dmls::engine
