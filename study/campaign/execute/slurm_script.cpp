#include "slurm_script.hpp"

#include <fmt/format.h>

namespace dmls::campaign {

namespace {

/// A word for the shell, single-quoted.
std::string quoted(const std::filesystem::path& path) {
  std::string text = "'";
  for (const char c : path.string()) text += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return text + "'";
}

std::string points_script(const SlurmCampaign& c) {
  const int tasks = (c.points + c.points_per_task - 1) / c.points_per_task;
  return fmt::format(
      R"sh(#!/usr/bin/env bash
# Campaign '{name}': task i of this array runs design points {per}i+1 .. {per}i+{per} into its own
# partial store, {plain_dir}/partials/<first>-<last>/. A task that fails costs its slice only: the merge
# job runs the missing points again.
#SBATCH --job-name=dmls-{name}-points
#SBATCH --array=0-{last_task}
#SBATCH --ntasks=1
#SBATCH --cpus-per-task={threads}
#SBATCH --output={plain_dir}/slurm/points-%A_%a.log
set -euo pipefail
first=$(( SLURM_ARRAY_TASK_ID * {per} + 1 ))
last=$(( first + {per} - 1 ))
if [ "$last" -gt {points} ]; then last={points}; fi
exec {exe} --threads "$SLURM_CPUS_PER_TASK" {file} -o {dir} --points "$first-$last"
)sh",
      fmt::arg("name", c.name), fmt::arg("per", c.points_per_task),
      fmt::arg("dir", quoted(c.directory)), fmt::arg("last_task", tasks - 1),
      fmt::arg("threads", c.threads), fmt::arg("plain_dir", c.directory.string()),
      fmt::arg("points", c.points), fmt::arg("exe", quoted(c.executable)),
      fmt::arg("file", quoted(c.campaign_file)));
}

std::string merge_script(const SlurmCampaign& c) {
  return fmt::format(
      R"sh(#!/usr/bin/env bash
# Campaign '{name}': after the array, folds the partial stores into {plain_dir}, then runs the campaign
# there: the points no task finished (or that failed), then the analysis (surrogates, refinement
# rounds, verification), as a run on one node would.
#SBATCH --job-name=dmls-{name}-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task={threads}
#SBATCH --output={plain_dir}/slurm/merge-%j.log
set -euo pipefail
{exe} merge {dir}
exec {exe} --threads "$SLURM_CPUS_PER_TASK" {file} -o {dir}
)sh",
      fmt::arg("name", c.name), fmt::arg("dir", quoted(c.directory)),
      fmt::arg("threads", c.threads), fmt::arg("plain_dir", c.directory.string()),
      fmt::arg("exe", quoted(c.executable)), fmt::arg("file", quoted(c.campaign_file)));
}

std::string submit_script(const SlurmCampaign& c) {
  return fmt::format(
      R"sh(#!/usr/bin/env bash
# Submits campaign '{name}': the job array of its {points} design points, then the merge job,
# which starts when every task of the array has ended (afterany: also after failed tasks).
set -euo pipefail
cd "$(dirname "$0")"
array=$(sbatch --parsable points.sbatch)
sbatch --dependency=afterany:"${{array%%;*}}" merge.sbatch
)sh",
      fmt::arg("name", c.name), fmt::arg("points", c.points));
}

}  // namespace

std::vector<std::pair<std::string, std::string>> slurm_scripts(const SlurmCampaign& campaign) {
  return {{"points.sbatch", points_script(campaign)},
          {"merge.sbatch", merge_script(campaign)},
          {"submit.sh", submit_script(campaign)}};
}

}  // namespace dmls::campaign
