"""Probe (session 32): the imitation warm start's first passes under this process's kernel settings.

    ONEDNN_MAX_CPU_ISA=AVX512_CORE python pretrain_probe.py CONFIG PASSES [BF16]

Builds the run's Trainer as `lognav train` does (seed, initial weights, ORCA demonstrations), runs PASSES
cloning passes and prints one line: the kernel-pinning variables set, ATen's CPU capability, the bf16
flag, a hash of the initial weights and of the demonstrations, and each pass's bc / value loss with full
precision (to compare bit for bit with another machine's `pretrain.csv`). BF16: 1 or 0 overrides the
config. probe_chain.sh and probe_chain2.sh are the two sweeps this session ran (paths as on its machine).
Rewritten after the sweeps to run the passes through `Trainer._pretrain` (the sweeps' version called
`imitation.pretrain` with the same arguments); it prints the logs' first line again, bit for bit.
"""

import csv
import hashlib
import os
import sys
import tempfile
from pathlib import Path

import torch

from lognav.machine import KERNEL_ENV
from lognav.train.config import load_config
from lognav.train.trainer import Trainer

cfg_path, passes = sys.argv[1], int(sys.argv[2])
cfg = load_config(cfg_path)
update = {"pretrain": cfg.pretrain.model_copy(update={"epochs": passes})}
if len(sys.argv) > 3:
    update["bf16"] = sys.argv[3] == "1"
cfg = cfg.model_copy(update=update)
with tempfile.TemporaryDirectory() as d:
    tr = Trainer(cfg, d)
    init = hashlib.sha256(b"".join(v.numpy().tobytes() for v in tr.model.state_dict().values()))
    demos = tr._demonstrations(False)  # collected again inside _pretrain: the same data (same seed)
    data = hashlib.sha256(b"".join(demos[k].tobytes() for k in ("frames", "act", "ret")))
    tr._pretrain(False)  # the cloning passes as `lognav train` runs them; writes pretrain.csv
    with open(Path(d) / "pretrain.csv", newline="") as f:
        rows = list(csv.DictReader(f))
env = {k: os.environ[k] for k in KERNEL_ENV if k in os.environ}
losses = " ".join(f"{r['bc_loss']}/{r['v_loss']}" for r in rows)
print(
    env,
    "cap",
    torch.backends.cpu.get_cpu_capability(),
    "bf16",
    cfg.bf16,
    "init",
    init.hexdigest()[:12],
    "demos",
    data.hexdigest()[:12],
    losses,
    flush=True,
)
