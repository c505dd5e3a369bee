#!/usr/bin/env bash
# Train the eight shipped configs one after another (2-core machines: one training at a time), then the
# seed-variance rerun of logmap-comb1. Resumable: rerun the script and each run continues from latest.pt.
# Usage: nohup scripts/train_all.sh > runs/train_all.log 2>&1 &
set -euo pipefail
cd "$(dirname "$0")/.."
LOGNAV=${LOGNAV:-.venv/bin/lognav}
RUNS=${RUNS:-runs}
ORDER=${ORDER:-"logmap-comb1 logmap-comb2 gridmap-comb1 gridmap-comb2 sensor-comb1 sensor-comb2 angular-comb1 angular-comb2"}
for name in $ORDER; do
  dir="$RUNS/$name"
  if [[ -f "$dir/latest.pt" ]]; then
    echo "== $(date -u +%T) resume $name"
    "$LOGNAV" train --resume "$dir"
  else
    echo "== $(date -u +%T) start $name"
    "$LOGNAV" train --config "configs/$name.yaml" --out "$dir"
  fi
done
echo "== $(date -u +%T) all done"
