#!/bin/bash
C=/work/main/benchmarks/results/session28-test-size/logmapmax-comb1_s3/config.yaml; P=/work/main/.venv/bin/python
run() { env "$@" $P pretrain_probe.py $C 1 2>&1 | tail -1; }
run ATEN_CPU_CAPABILITY=avx2
run ONEDNN_MAX_CPU_ISA=AVX512_CORE
run ONEDNN_MAX_CPU_ISA=AVX2
run MKL_CBWR=AVX2
run MKL_ENABLE_INSTRUCTIONS=AVX2
run ATEN_CPU_CAPABILITY=avx2 ONEDNN_MAX_CPU_ISA=AVX2 MKL_CBWR=AVX2
run ONEDNN_MAX_CPU_ISA=AVX512_CORE_VNNI
run ONEDNN_MAX_CPU_ISA=AVX512_CORE_AMX
echo DONE
