#!/bin/bash
P=/work/main/.venv/bin/python
R=/work/main/benchmarks/results/session28-test-size
run() { c=$1; shift; env "$@" $P pretrain_probe.py $c 12 2>&1 | tail -1; }
for s in 3 4 5; do
  run $R/logmapmax-comb1_s$s/config.yaml
  run $R/logmapmax-comb1_s$s/config.yaml ONEDNN_MAX_CPU_ISA=AVX512_CORE
done
run /work/main/configs/logmap-comb1.yaml ONEDNN_MAX_CPU_ISA=AVX512_CORE
echo DONE
