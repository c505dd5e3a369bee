"""Which oneDNN kernels one forward + backward of the shipped log-map network runs (session 32).

    ONEDNN_VERBOSE=1 [ONEDNN_MAX_CPU_ISA=AVX512_CORE] python onednn_kernels.py BF16 2>&1 \
        | grep '^onednn_verbose.*,exec,' | grep -v reorder | awk -F, '{print $6","$7","$8}' | sort | uniq -c

BF16 1: under bfloat16 autocast, as the PPO update and the cloning passes run; 0: float32. A batch of 500
(the minibatch size) of random frames; the kernels depend on the shapes, not the values.
`onednn_kernels.txt` is what this printed on session 32's AMD EPYC, default and capped.
"""

import sys
from pathlib import Path

import torch

from lognav.train.config import load_config
from lognav.train.rollout import make_model

cfg = load_config(Path(__file__).resolve().parents[3] / "configs" / "logmap-comb1.yaml")
torch.manual_seed(0)
model = make_model(cfg.model_dump())
frames, goal = torch.rand(500, 3, 48, 48), torch.rand(500, 3)
with torch.autocast("cpu", dtype=torch.bfloat16, enabled=sys.argv[1] == "1"):
    mean, value = model.actor(frames, goal), model.value(frames, goal)
(mean.float().pow(2).sum() + value.float().pow(2).sum()).backward()
