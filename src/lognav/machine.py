"""The machine a job runs on: recorded in every training checkpoint and on every model card.

Why: a training run repeats bit for bit only on the same kind of CPU with the same kernels. PyTorch's CPU
kernels (oneDNN for the convolutions and bf16 matmuls, MKL for LAPACK) are picked by the CPU's instruction
sets, so the same seed on an Intel Xeon and on an AMD EPYC with AVX-512 BF16 parts at the first cloning
pass, while the simulator and the ORCA demonstrations stay bit-identical (docs/findings.md, "Retraining
across machines"; benchmarks/results/session32-isa/). Before session 32 a run's CPU had to be read from the
session notes; now the run says.
"""

from __future__ import annotations

import os
import platform
from pathlib import Path

# instruction sets that change which kernels oneDNN / MKL run (and so the rounding of the update)
NUMERIC_FLAGS = ("avx2", "avx512f", "avx512_vnni", "avx512_bf16", "amx_bf16")
# environment variables that pin those kernels (oneDNN's ISA cap, ATen's dispatch, MKL's code path)
KERNEL_ENV = (
    "ONEDNN_MAX_CPU_ISA",
    "DNNL_MAX_CPU_ISA",
    "ATEN_CPU_CAPABILITY",
    "MKL_CBWR",
    "MKL_ENABLE_INSTRUCTIONS",
)


def _cpuinfo() -> tuple[str, set[str]]:
    """(model name, flags) of the first processor in /proc/cpuinfo; platform.processor() (or 'unknown') and
    no flags where that file is absent."""
    model, flags = None, None
    try:
        lines = Path("/proc/cpuinfo").read_text().splitlines()
    except OSError:
        lines = []
    for line in lines:
        key, _, value = line.partition(":")
        if key.strip() == "model name" and model is None:
            model = value.strip()
        elif key.strip() == "flags" and flags is None:
            flags = set(value.split())
    return model or platform.processor() or "unknown", flags or set()


def machine_info() -> dict:
    """The CPU model, the numerics-relevant instruction sets it has, logical cores, ATen's CPU capability,
    any kernel-pinning environment variables, and the Python, torch and GPU this process sees."""
    import torch

    model, flags = _cpuinfo()
    return {
        "cpu": model,
        "cpu_flags": [f for f in NUMERIC_FLAGS if f in flags],
        "logical_cores": os.cpu_count(),
        "aten_capability": torch.backends.cpu.get_cpu_capability(),
        "kernel_env": {k: os.environ[k] for k in KERNEL_ENV if k in os.environ},
        "python": platform.python_version(),
        "torch": str(torch.__version__),
        "gpu": torch.cuda.get_device_name(0) if torch.cuda.is_available() else "none (CPU only)",
    }


def describe(info: dict) -> str:
    """One line for logs and cards, e.g. 'AMD EPYC (avx2, avx512f, avx512_vnni, avx512_bf16), 2 logical cores,
    torch 2.13.0+cpu', then a GPU and kernel pins where there are any. Older records without the newer keys
    are described with what they have."""
    flags = info.get("cpu_flags")
    text = str(info.get("cpu", "unknown CPU"))
    if flags is not None:
        text += f" ({', '.join(flags) or 'no AVX2'})"
    text += f", {info.get('logical_cores', '?')} logical cores, torch {info.get('torch', '?')}"
    gpu = info.get("gpu")
    if gpu and not gpu.startswith("none"):
        text += f", GPU {gpu}"
    for k, v in (info.get("kernel_env") or {}).items():
        text += f", {k}={v}"
    return text
