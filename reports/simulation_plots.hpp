#pragma once
// The plots of one simulation: the mean bed temperature over time with the stages shaded, and the
// bed at the end of the laser stage seen from above (coloured by temperature, and by heat flow)
// with the scan path over it, and in a vertical section.

#include <optional>
#include <string>
#include <vector>

#include "csv/csv_reader.hpp"
#include "reports/plot.hpp"
#include "reports/simulation_files.hpp"
#include "reports/snapshot_reader.hpp"

namespace dmls::reports {

/// Mean temperature of the bed and of the scanned region against time, over the laser and hold
/// stages (the whole run when it has none), each stage shaded and named.
Plot temperature_history_plot(const csv::CsvFile& timeseries, const std::vector<StageSpan>& stages);

enum class BedField { temperature, heat_flow };

/// The particles from above, at their size, the highest drawn last, coloured by `field`; the
/// laser's path (beam on) drawn over them when `scan_path` is given, and the scan area as a
/// dashed rectangle when `scan_area` is.
Plot bed_top_view_plot(const ParticleFrame& frame, BedField field,
                       const std::optional<csv::CsvFile>& scan_path,
                       const std::optional<ScanArea>& scan_area = std::nullopt);

/// The particles within a slab through the hottest particle (normal to y, a largest particle
/// diameter thick), seen from the side, coloured by temperature: how deep the heat went.
Plot bed_section_plot(const ParticleFrame& frame);

/// The rows of a time series in its laser and hold stages, or all rows when there are none.
std::vector<std::size_t> thermal_rows(const csv::CsvFile& timeseries);

}  // namespace dmls::reports
