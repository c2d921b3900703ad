#pragma once
// The plots of a campaign, from its store: the design as a scatter matrix; each response against
// each factor; the temperature history of every point with chosen points highlighted; the
// objective in run order (the optimisation/refinement history, by round); and, from the tables
// of the fit (docs/reports.md), contour maps, slices with ±2σ, the leave-one-out parity plot and
// the Sobol' indices. Functions returning optional give nothing when their input file is absent.

#include <optional>
#include <string>
#include <vector>

#include "reports/analysis_files.hpp"
#include "reports/campaign_files.hpp"
#include "reports/plot.hpp"

namespace dmls::reports {

/// A point picked out in the overlays: its id and why (best, worst, verification).
struct ChosenPoint {
  int id = 0;
  std::string label;
};

Plot design_matrix_plot(const CampaignFiles& files);
Plot response_factor_plot(const CampaignFiles& files, std::size_t response);
/// The points drawn in colour: the best and the worst run by the objective and the verification
/// point, each once for each of these it is (a point of several replicate runs once); without an
/// objective, each point labelled by its factor values, when there are few enough to tell apart.
std::vector<ChosenPoint> chosen_points(const CampaignFiles& files);
Plot point_temperatures_plot(const CampaignFiles& files, const std::vector<ChosenPoint>& chosen);
/// `constraints` (optimum.json's) decide which points count for the best value so far: a point
/// that breaks one of them is drawn but never the best.
Plot objective_history_plot(const CampaignFiles& files, std::size_t objective, bool maximize,
                            const std::vector<OptimumConstraint>& constraints);

/// The values a response can take (surrogate.json's range, SI): a surrogate's prediction
/// outside it is drawn at the bound, and the caption says over how much of the plot.
struct ResponseRange {
  std::optional<double> minimum{};
  std::optional<double> maximum{};
};

/// The surrogate's mean (colour, contours) and the design points over two factors, from
/// surrogate_grid_<response>.csv; the optimum marked when given (factor key -> SI value).
std::optional<Plot> surrogate_map_plot(const CampaignFiles& files, std::size_t response,
                                       const std::vector<std::pair<std::string, double>>& optimum,
                                       const ResponseRange& range = {});
/// The surrogate's mean and ±2σ band along each factor through the optimum (else the design
/// centre, as the campaign chose when it wrote them), from slice_<response>_<factor key>.csv.
std::optional<Plot> surrogate_slices_plot(const CampaignFiles& files, std::size_t response,
                                          bool through_optimum, const ResponseRange& range = {});
/// The trade-off (optimize.trade_off): the Pareto front of the objective against the second goal
/// on the surrogates (pareto.csv, ±2σ of one run held inside the objective's `range`), each
/// finished point's mean, the recommended point, and the trade-off's own limits with their
/// infeasible side shaded. Nothing without a trade-off or a front.
std::optional<Plot> trade_off_plot(const CampaignFiles& files, const OptimumRecord& optimum,
                                   const ResponseRange& range);
/// Leave-one-out predictions (±2σ) against the observed values, from loo_<response>.csv.
std::optional<Plot> loo_parity_plot(const CampaignFiles& files, std::size_t response);
/// Main-effect curves of one response (main_effects.csv), one panel per factor.
std::optional<Plot> main_effects_plot(const CampaignFiles& files, const csv::CsvFile& effects,
                                      std::size_t response);
/// First-order and total Sobol' indices with their intervals, from sensitivity.csv.
std::optional<Plot> sobol_plot(const CampaignFiles& files, const csv::CsvFile& sensitivity,
                               std::size_t response);

}  // namespace dmls::reports
