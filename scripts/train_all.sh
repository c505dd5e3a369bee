#!/usr/bin/env bash
# Train the eight shipped configs one after another (2-core machines: one training at a time), then the
# extra runs in EXTRA (default: the logmap-comb1 retrain from its config, seed 0 uninterrupted, and seed 1,
# which measure retrain reproducibility and seed variance).
# Resumable: rerun the script and each run continues from its latest.pt; finished runs are skipped, and runs
# finished with fewer epochs than their config now asks for are resumed to it.
# Usage: mkdir -p runs && nohup scripts/train_all.sh > runs/train_all.log 2>&1 &
#   ORDER="logmap-comb1 ..." EXTRA="out_name=config_name@seed ..." RUNS=runs scripts/train_all.sh
set -euo pipefail
cd "$(dirname "$0")/.."
LOGNAV=${LOGNAV:-.venv/bin/lognav}
RUNS=${RUNS:-runs}
ORDER=${ORDER:-"logmap-comb1 logmap-comb2 gridmap-comb1 gridmap-comb2 sensor-comb1 sensor-comb2 angular-comb1 angular-comb2"}
EXTRA=${EXTRA:-"logmap-comb1-retrain=logmap-comb1@0 logmap-comb1-seed1=logmap-comb1@1"}

epochs_of() { awk '/^epochs:/ {print $2; exit}' "$1"; }

train() {  # out_name config_name seed("" = the config's)
  local dir="$RUNS/$1" want
  want=$(epochs_of "configs/$2.yaml")
  if [[ -f "$dir/DONE" && $(epochs_of "$dir/config.yaml") -ge $want ]]; then
    echo "== $(date -u +%T) $1 already done"
    return
  elif [[ -f "$dir/latest.pt" ]]; then
    # also a finished run of a shorter budget (e.g. 150 epochs before session 7): it goes on to the config's
    echo "== $(date -u +%T) resume $1 to epoch $want"
    "$LOGNAV" train --resume "$dir" --epochs "$want"
  else
    echo "== $(date -u +%T) start $1"
    "$LOGNAV" train --config "configs/$2.yaml" --out "$dir" ${3:+--seed "$3"}
  fi
  date -u +%FT%TZ > "$dir/DONE"
}

for name in $ORDER; do train "$name" "$name" ""; done
for spec in $EXTRA; do
  out=${spec%%=*}; rest=${spec#*=}
  train "$out" "${rest%@*}" "${rest#*@}"
done
echo "== $(date -u +%T) all done"
