#!/usr/bin/env bash
# The test LayeringCheck: scripts/check-layering.sh passes on this tree, and fails, naming the file,
# the line and the include, on copies of it with one forbidden include planted (one per direction
# docs/architecture.md forbids), while an allowed include in the same place passes.
#
#   tests/layering/test_check_layering.sh SOURCE_DIR
set -euo pipefail
source_dir="$(cd "$1" && pwd)"
check="$source_dir/scripts/check-layering.sh"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
failures=0

fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

if ! output="$(bash "$check" "$source_dir" 2>&1)"; then
  fail "the tree itself does not pass:"$'\n'"$output"
fi

# A copy of the libraries' folders with `include` added after the first line of `file`; the
# check must exit `expected` (0 or 1), and on 1 name file:2 and the include.
planted() {
  local file="$1" include="$2" expected="$3"
  local tree="$scratch/tree"
  rm -rf "$tree"
  mkdir -p "$tree/scripts"
  cp -R "$source_dir/engine" "$source_dir/optimizer" "$source_dir/csv" "$source_dir/reports" \
    "$source_dir/study" "$tree/"
  sed -i "1a $include" "$tree/$file"
  local status=0
  output="$(bash "$check" "$tree" 2>&1)" || status=$?
  if [[ $status -ne $expected ]]; then
    fail "$file with $include: exit $status, expected $expected:"$'\n'"$output"
  elif [[ $expected -eq 1 && "$output" != *"$file:2: $include"* ]]; then
    fail "$file with $include: the message does not name $file:2 and the include:"$'\n'"$output"
  fi
}

planted engine/vec3.hpp '#include "reports/report.hpp"' 1
planted engine/particles.cpp '#include "campaign/plan/responses.hpp"' 1
planted engine/particles.cpp '#include "optimizer/kriging.hpp"' 1
planted engine/particles.cpp '#include <config/config.hpp>' 1
planted optimizer/kriging.cpp '#include "engine/vec3.hpp"' 1
planted optimizer/kriging.cpp '#include "simulation/run_simulation.hpp"' 1
planted optimizer/design/sobol_design.cpp '#include "optimizer/kriging.hpp"' 1
planted csv/csv_table.cpp '#include "reports/report.hpp"' 1
planted reports/plot.cpp '#include "engine/vec3.hpp"' 1
planted reports/plot.cpp '#include "campaign/store/campaign_store.hpp"' 1
planted reports/plot.cpp '#include "../study/campaign/store/campaign_store.hpp"' 1
planted study/config/loader.cpp '#include "campaign/plan/responses.hpp"' 1
planted study/config/loader.cpp '#include "simulation/run_simulation.hpp"' 1
planted study/config/loader.cpp '#include "calibration/calibration_plan.hpp"' 1
planted study/config/loader.cpp '#include "validation/validation_case.hpp"' 1
planted study/config/loader.cpp '#include "optimizer/nlopt_support.hpp"' 1
planted study/simulation/run_simulation.cpp '#include "campaign/plan/responses.hpp"' 1
planted study/campaign/store/campaign_store.cpp '#include "cli/command_line.hpp"' 1
# Allowed directions pass.
planted optimizer/kriging.cpp '#include "design/sobol_design.hpp"' 0
planted reports/plot.cpp '#include "csv/csv_reader.hpp"' 0
planted study/campaign/store/campaign_store.cpp '#include "optimizer/kriging.hpp"' 0
planted study/config/loader.cpp '#include "config/units.hpp"' 0
planted engine/particles.cpp '#include <fmt/format.h>' 0

if [[ $failures -ne 0 ]]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "check-layering passes on the tree and refuses every planted forbidden include"
