#include "campaign/analyse/campaign_front.hpp"

#include "campaign/plan/responses.hpp"
#include "optimizer/pareto_front.hpp"

namespace dmls::campaign {

namespace {

/// The mean and the sd of one run of a response at a point: its surrogate's, else (a derived
/// column) the exact value with no spread.
std::pair<double, double> value_and_sd(const ResponseFits& fits, const std::string& response,
                                       const optimizer::PointFunction& exact,
                                       const Eigen::VectorXd& point) {
  const ResponseModel* model = fits.find(response);
  if (model == nullptr) return {exact(point), 0.0};
  const optimizer::Prediction p = model->model->predict(point.transpose());
  return {p.mean(0), simulation_sd(p)(0)};
}

bool meets(const std::vector<ResponseConstraint>& constraints, const std::string& response,
           double value) {
  for (const ResponseConstraint& c : constraints) {
    if (c.response != response) continue;
    if ((c.min && value < *c.min) || (c.max && value > *c.max)) return false;
  }
  return true;
}

}  // namespace

std::optional<CampaignFront> campaign_front(const AnalysisSettings& settings, const Plan& plan,
                                            const ResponseFits& fits,
                                            const CampaignProblem& problem,
                                            const optimizer::OptimisationResult& optimum) {
  if (!settings.trade_off) return std::nullopt;
  const TradeOffSettings& trade = *settings.trade_off;
  const std::string& objective = *settings.objective;
  // The algorithms the optimum was found with, even where the front drops every constraint:
  // where the trade-off's own limit is not active, the front's first point is then the optimum.
  optimizer::OptimiserSettings optimiser = settings.optimiser;
  optimiser.global_algorithm = optimum.global_algorithm;
  optimiser.local_algorithm = optimum.local_algorithm;
  const std::vector<optimizer::FrontPoint> front =
      optimizer::pareto_front(problem.space, problem.objective, settings.sense,
                              {trade.response, problem.trade_off, trade.sense},
                              problem.front_constraints, trade.levels, optimiser);

  std::vector<std::string> header;
  for (const Factor& f : plan.factors) header.push_back(f.key);
  header.insert(header.end(), {objective, objective + "_sd", trade.response, trade.response + "_sd",
                               "meets_trade_off_limits"});
  CampaignFront out;
  out.table = csv::CsvTable(header);
  nlohmann::json pairs = nlohmann::json::array();
  for (const optimizer::FrontPoint& p : front) {
    const auto [mean, sd] = value_and_sd(fits, objective, problem.objective, p.point);
    const auto [trade_mean, trade_sd] =
        value_and_sd(fits, trade.response, problem.trade_off, p.point);
    std::vector<csv::CsvCell> row;
    for (Eigen::Index j = 0; j < p.point.size(); ++j) row.emplace_back(p.point(j));
    row.insert(row.end(), {mean, sd, trade_mean, trade_sd,
                           meets(settings.constraints, trade.response, trade_mean) ? 1.0 : 0.0});
    out.table.add_row(std::move(row));
    nlohmann::json point = nlohmann::json::object();
    for (std::size_t j = 0; j < plan.factors.size(); ++j) {
      point[plan.factors[j].key] = p.point(static_cast<Eigen::Index>(j));
    }
    pairs.push_back({{"objective", mean}, {"trade_off", trade_mean}, {"point", point}});
  }
  out.record = {{"response", trade.response},
                {"unit", find_response(trade.response)->unit},
                {"sense", trade.sense == optimizer::Sense::maximise ? "maximize" : "minimize"},
                {"at_optimum", problem.trade_off(optimum.point)},
                {"levels", trade.levels},
                {"file", "pareto.csv"},
                {"front", pairs}};
  return out;
}

}  // namespace dmls::campaign
