"""Session 32's tables: the shipped Comb1 config trained on an AMD EPYC with oneDNN capped at AVX512_CORE.

    python benchmarks/results/session32-isa/summarize.py

Each `isa_sS/` is `ONEDNN_MAX_CPU_ISA=AVX512_CORE lognav train --config configs/logmap-comb1.yaml --seed S`
from a fresh clone (oneDNN without its AVX-512 BF16 / VNNI kernels, so the bf16 update is emulated in
float32 as on an AVX-512 Xeon without BF16), with its config, log.csv and `eval_sampled_50ep.json` (Table
II's protocol: 50 episodes, sampled actions, on circle1 / circle2 / cross / corridor). Compared with session
31's default-kernel draws on the same CPU (`../session31-linear/ship_sS/`) and with the Intel Xeon draws
(`../session22-crowd12/`, `../session23-crowd12-confirm/`). The tables are session 30's `comb1_table` and
session 31's `warp_table`; the last lines judge `rules.md`.
"""

from __future__ import annotations

import csv
import importlib.util
import json
import math
from pathlib import Path

HERE = Path(__file__).resolve().parent


def load(folder: str, name: str):
    spec = importlib.util.spec_from_file_location(name, HERE.parent / folder / "summarize.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


TRAIN_COLUMNS = ("TrainReach", "TrainCollide", "TrainTimeout", "ReachRate", "log_std_v", "log_std_w", "kl")


def log_rows(run: Path) -> list[dict]:
    """The rows of `run/log.csv`, one dict per epoch (values as written: strings, "" or "nan" where none)."""
    with open(run / "log.csv", newline="") as f:
        return list(csv.DictReader(f))


def window_mean(rows: list[dict], field: str, first: int, last: int) -> float:
    """Mean of `field` over epochs `first`-`last` of `log_rows`, skipping rows without a value (untested
    epochs); nan where no row has one."""
    v = [
        float(r[field])
        for r in rows
        if first <= int(r["epoch"]) <= last and r.get(field) not in (None, "", "nan")
    ]
    return sum(v) / len(v) if v else math.nan


def training_table(runs: list[tuple[str, Path]], first: int = 100, last: int = 250) -> None:
    """Means over epochs `first`-`last` of each run's log.csv: the training worlds' outcome rates, the
    in-training test reach, the log-stds and the KL (do the CPUs train differently where they train?)."""
    print(f"\n### Training statistics, means over epochs {first}-{last} of log.csv\n")
    print("| run | " + " | ".join(TRAIN_COLUMNS) + " |")
    print("|---|" + "---|" * len(TRAIN_COLUMNS))
    for name, run in runs:
        if not (run / "log.csv").exists():
            continue
        rows = log_rows(run)
        means = [window_mean(rows, c, first, last) for c in TRAIN_COLUMNS]
        cells = ["-" if math.isnan(m) else f"{m:.3f}" for m in means]
        print(f"| {name} | " + " | ".join(cells) + " |")


def cpu_test(s30, amd: Path) -> None:
    """b-e of every draw of the shipped config, Intel against AMD (all settings), with a two-sided
    Mann-Whitney U test (exact; scipy). A post-hoc test: the question came from looking at these draws."""
    from scipy.stats import mannwhitneyu

    def be(run: Path) -> float:
        return s30.scores(json.loads((run / "eval_sampled_50ep.json").read_text()))[2]

    intel = [be(s30.shipped_run(seed)) for seed in range(6)]
    runs = [amd / f"ship_s{seed}" for seed in range(4)] + [amd / "fp32_s0"] + sorted(HERE.glob("isa_s*"))
    amd_be = [be(r) for r in runs if (r / "eval_sampled_50ep.json").exists()]
    u = mannwhitneyu(amd_be, intel, alternative="two-sided", method="exact")

    def line(values: list[float]) -> str:
        return f"{' / '.join(f'{v:.3f}' for v in sorted(values))}, mean {sum(values) / len(values):.3f}"

    print("\n### Every draw of the shipped config: b-e by CPU\n")
    print(f"- Intel Xeon ({len(intel)}): {line(intel)}")
    print(f"- AMD EPYC ({len(amd_be)}: default, float32-update and capped kernels): {line(amd_be)}")
    pairs = len(amd_be) * len(intel)
    print(
        f"- Mann-Whitney U (AMD-above-Intel pairs) {u.statistic:.0f} of {pairs}, two-sided p {u.pvalue:.3f} (post hoc)"
    )


def main() -> None:
    s30, s31 = load("session30-batch", "s30"), load("session31-linear", "s31")
    print(
        "### AVX512_CORE kernels on the AMD EPYC against the shipped recipe's Intel draws of the same seed\n"
    )
    s30.comb1_table(HERE, "isa_s", "AVX512_CORE on AMD")
    amd = HERE.parent / "session31-linear"
    s31.warp_table(
        s30,
        "Per seed: Intel Xeon, AMD EPYC default kernels (session 31), AMD EPYC with AVX512_CORE (this session)",
        [
            ("Intel Xeon", s30.shipped_run),
            ("AMD default", lambda seed: amd / f"ship_s{seed}"),
            ("AMD AVX512_CORE", lambda seed: HERE / f"isa_s{seed}"),
        ],
    )
    s31.warp_table(
        s30,
        "Same CPU, same seeds: default kernels against AVX512_CORE",
        [
            ("AMD default", lambda seed: amd / f"ship_s{seed}"),
            ("AMD AVX512_CORE", lambda seed: HERE / f"isa_s{seed}"),
        ],
    )
    amd_runs = [(f"AMD default s{seed}", amd / f"ship_s{seed}") for seed in range(4)]
    training_table(
        [(f"Intel s{seed}", s30.shipped_run(seed)) for seed in range(6)]
        + amd_runs
        + [("AMD float32 update s0", amd / "fp32_s0")]
        + [(f"AMD AVX512_CORE s{seed}", HERE / f"isa_s{seed}") for seed in range(4)]
    )
    cpu_test(s30, amd)
    runs = sorted(HERE.glob("isa_s*/eval_sampled_50ep.json"))
    if runs:
        scored = [s30.scores(json.loads(p.read_text())) for p in runs]
        mean_be = sum(be for _, _, be in scored) / len(scored)
        passing = sum(ar[3] >= 0.2 for ar, _, _ in scored)
        if mean_be >= 0.66 and passing >= 2:
            verdict = "kernels a likely cause"
        elif mean_be <= 0.60:
            verdict = "not the cause"
        else:
            verdict = "undecided"
        print(
            f"\nrule (rules.md) over {len(scored)} seed(s): mean b-e {mean_be:.3f}, corridor >= 0.2 in {passing}: "
            f"**{verdict}**"
        )


if __name__ == "__main__":
    main()
