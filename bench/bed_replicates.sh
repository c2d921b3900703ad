#!/usr/bin/env bash
# Pours a bed with seeds 1..N (powder.seed) and prints, per seed and as mean and sample standard
# deviation over the seeds, the time each stage took and the structure of the bed after the
# recoat (summary.json `bed_after_recoat`, study/simulation/bed_structure.hpp): the spread a
# faster way of making beds must stay within (docs/performance.md, "Beds at the engine's rate").
#
#   bash bench/bed_replicates.sh [N=5] [input=bench/reference_bed.toml] [dmls-study=build/study/dmls-study]
#   bash bench/bed_replicates.sh 5 bench/reference_bed_normal.toml   # a spread of sizes
set -euo pipefail
cd "$(dirname "$0")/.."
seeds=${1:-5}
input=${2:-bench/reference_bed.toml}
program=${3:-build/study/dmls-study}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for seed in $(seq 1 "$seeds"); do
  if grep -q '^\[powder\]' "$input"; then
    sed "s/^\[powder\]\$/[powder]\nseed = $seed/" "$input" > "$work/seed$seed.toml"
  else
    { cat "$input"; printf '\n[powder]\nseed = %d\n' "$seed"; } > "$work/seed$seed.toml"
  fi
  "$program" --quiet simulate "$work/seed$seed.toml" -o "$work/out$seed" > /dev/null
done
python3 - "$work" "$seeds" <<'PY'
import json, statistics, sys
work, n = sys.argv[1], int(sys.argv[2])
columns = [("wall_s", None), ("deposit_s", None), ("recoat_s", None), ("particles", "particles"),
           ("solid_fraction", "solid_fraction"), ("coordination", "coordination_number"),
           ("roughness_um", "surface_roughness"), ("surface_um", "mean_surface_height"),
           ("d10_um", "d10"), ("d50_um", "d50"), ("d90_um", "d90")]
rows = []
for seed in range(1, n + 1):
    s = json.load(open(f"{work}/out{seed}/summary.json"))
    b = s["bed_after_recoat"]
    stage = {x["type"]: x["wall_seconds"] for x in s["stages"]}
    row = [s["wall_seconds"], stage["deposit"], stage["recoat"]]
    for name, key in columns[3:]:
        row.append(b[key] * (1e6 if name.endswith("_um") else 1))
    rows.append(row)
print("seed " + " ".join(f"{c:>14}" for c, _ in columns))
for seed, row in enumerate(rows, 1):
    print(f"{seed:>4} " + " ".join(f"{v:>14.6g}" for v in row))
for label, f in (("mean", statistics.mean), ("sd", statistics.stdev)):
    print(f"{label:>4} " + " ".join(f"{f([r[k] for r in rows]):>14.6g}" for k in range(len(columns))))
PY
