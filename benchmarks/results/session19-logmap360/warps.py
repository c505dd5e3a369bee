"""The two readings of the paper's warp side by side: the shipped log map (48 sectors at their true
bearings, front half-disc) and `logmap360` (the sectors spread over the whole disc), with the ring image
before the warp (`logpolar`).

Prints, per near ring k (0.13-1.0 m), the pixels that show it and how many of the 48 sectors they
cover under each reading, and draws one env_a_narrow robot's three images to `warps.png`.

    python benchmarks/results/session19-logmap360/warps.py [--seed 0] [--robot 0]
"""

import argparse
from pathlib import Path

import numpy as np

from lognav.sensing.logmap import log_map, log_map_360, pixel_sector_ring, ring_image
from lognav.sensing.scan import ring_bounds
from lognav.sim import World

HERE = Path(__file__).resolve().parent


def near_table() -> str:
    bounds = ring_bounds()
    rows = [
        "| ring | distance (m) | log map: pixels / sectors | logmap360: pixels / sectors |",
        "|---|---|---|---|",
    ]
    tables = [pixel_sector_ring(180), pixel_sector_ring(360)]
    for k in range(48):
        if not 0.13 <= bounds[k] < 1.0:
            continue
        cells = []
        for sector, ring in tables:
            shown = np.unique(sector[(ring == k) & (sector >= 0)])
            cells.append(f"{int(((ring == k) & (sector >= 0)).sum())} / {len(shown)}")
        rows.append(f"| {k} | {bounds[k]:.2f}-{bounds[k + 1]:.2f} | {cells[0]} | {cells[1]} |")
    for name, (sector, ring) in zip(("log map", "logmap360"), tables, strict=True):
        ok = sector >= 0
        n_cells = len(set(zip(sector[ok].tolist(), ring[ok].tolist(), strict=True)))
        rows.append(f"\n{name}: {int(ok.sum())} pixels show {n_cells} of the 2,304 (sector, ring) cells")
    return "\n".join(rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--robot", type=int, default=0)
    args = ap.parse_args()
    print(near_table())

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    world = World.from_scenario("env_a_narrow", seed=args.seed)
    scan = np.asarray(world.scans)[args.robot : args.robot + 1]
    images = [
        ("log map (shipped: true bearings, front half)", log_map(scan)[0]),
        ("logmap360 (sectors over the whole disc)", log_map_360(scan)[0]),
        ("ring image before the warp (logpolar)", ring_image(scan)[0].T[::-1, ::-1]),
    ]
    fig, axes = plt.subplots(1, 3, figsize=(12, 4.3))
    for ax, (title, img) in zip(axes, images, strict=True):
        ax.imshow(img, cmap="gray_r", vmin=0, vmax=1, interpolation="nearest")
        ax.set_title(title, fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
    axes[2].set_xlabel("sector (the robot's left on the left)")
    axes[2].set_ylabel("ring (near at the bottom)")
    fig.suptitle(
        f"env_a_narrow, seed {args.seed}, robot {args.robot}: 1 obstacle (black), 0 free, 0.5 unknown"
    )
    fig.tight_layout()
    fig.savefig(HERE / "warps.png", dpi=110)
    print(f"\nwrote {HERE / 'warps.png'}")


if __name__ == "__main__":
    main()
