#include "optimizer/noise_summary.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "design/sobol_design.hpp"

namespace dmls::optimizer {

NoiseSummary noise_summary(const Surrogate& model, int samples) {
  if (samples < 2) throw std::invalid_argument("the noise summary needs at least 2 samples");
  const TrainingData& data = model.data();
  const Eigen::MatrixXd points = data.space().cube().from_cube(
      design::sobol_design(samples, static_cast<int>(data.space().dimension())));
  const Eigen::VectorXd mean = model.mean(points);
  NoiseSummary summary;
  summary.noise_sd = std::sqrt(model.predict(data.x().topRows(1)).noise_variance);
  summary.signal_sd =
      std::sqrt((mean.array() - mean.mean()).square().sum() / static_cast<double>(samples - 1));
  summary.ratio = summary.noise_sd > 0.0 ? summary.signal_sd / summary.noise_sd
                                         : std::numeric_limits<double>::infinity();
  const double mean_noise_sd = summary.noise_sd / std::sqrt(data.replicates().mean());
  summary.distinguishable =
      summary.signal_sd > 0.0 && summary.signal_sd >= distinguishable_multiple * mean_noise_sd;
  return summary;
}

}  // namespace dmls::optimizer
