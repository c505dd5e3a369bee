"""Session 21: the nearest-sample log map beside the max-over-cells one (`logmapmax`), for robots of
`narrow` (seed 0), and how many ring-image cells each warp shows per distance band.

Run: ``python benchmarks/results/session21-logmapmax/maps.py`` (writes maps.png and maps.md here).
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from lognav.sensing.logmap import log_map, log_map_max, pixel_cells, pixel_sector_ring
from lognav.sensing.scan import ring_bounds
from lognav.sim import World

HERE = Path(__file__).parent


def shown_cells() -> tuple[np.ndarray, np.ndarray]:
    """(48, 48) bool per (sector, ring): drawn by at least one pixel, nearest-sample and max warps."""
    sec, ring = pixel_sector_ring()
    nearest = np.zeros((48, 48), bool)
    nearest[sec[sec >= 0], ring[sec >= 0]] = True
    cells = np.concatenate(pixel_cells())
    cover = np.zeros(48 * 48, bool)
    cover[cells[cells < 48 * 48]] = True
    return nearest, cover.reshape(48, 48)


def main() -> None:
    nearest, cover = shown_cells()
    b = ring_bounds()
    lines = [
        "| rings | metres | cells shown, nearest sample | cells shown, max over cells |",
        "|---|---|---|---|",
    ]
    for lo in range(0, 48, 6):
        hi = lo + 6
        shares = f"{nearest[:, lo:hi].mean():.2f} | {cover[:, lo:hi].mean():.2f}"
        lines.append(f"| {lo}-{hi - 1} | {b[lo]:.2f}-{b[hi]:.2f} | {shares} |")
    lines.append(f"| all | 0-6 | {nearest.sum()} of 2304 | {cover.sum()} of 2304 |")
    world = World.from_scenario("narrow", seed=0)
    a, m = log_map(world.scans), log_map_max(world.scans)
    lines += ["", "Obstacle pixels per map, `narrow` seed 0, robots 0-5:", ""]
    lines.append("nearest sample: " + ", ".join(str(int(v)) for v in (a == 1).sum(axis=(1, 2))))
    lines.append("max over cells: " + ", ".join(str(int(v)) for v in (m == 1).sum(axis=(1, 2))))
    (HERE / "maps.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    fig, ax = plt.subplots(2, 3, figsize=(9, 6))
    for r in range(3):
        ax[0, r].imshow(a[r], cmap="gray_r", vmin=0, vmax=1)
        ax[0, r].set_title(f"log map, robot {r}")
        ax[1, r].imshow(m[r], cmap="gray_r", vmin=0, vmax=1)
        ax[1, r].set_title(f"max over cells, robot {r}")
    for x in ax.ravel():
        x.set_xticks([])
        x.set_yticks([])
    fig.tight_layout()
    fig.savefig(HERE / "maps.png", dpi=90)


if __name__ == "__main__":
    main()
