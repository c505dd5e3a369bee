#!/bin/bash
cd /work/main
d=runs/s12/gridstep_s2
.venv/bin/python -m lognav train --config configs/gridmap-comb1.yaml --seed 2 --out $d > runs/s12/gridstep_s2.log 2>&1 && date > $d/DONE
.venv/bin/python -m lognav eval --policy $d/best.pt --scenario circle1 circle2 cross corridor --episodes 50 --json --no-progress --threads 2 > $d/eval_50ep.json.tmp 2> $d/eval.err && mv $d/eval_50ep.json.tmp $d/eval_50ep.json
