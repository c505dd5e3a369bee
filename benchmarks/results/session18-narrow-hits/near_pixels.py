"""How many pixels of the 48 x 48 log map show each of the first rings (the robot's near field).

Prints, per ring k: its distance band (m from the lidar, paper's f(x) = e^x - 1 rings, 6 m range), the
pixels that show it and how many of the 48 sectors those pixels cover. `logpolar` (the image before the
warp) shows every (sector, ring) cell.
"""

import numpy as np

from lognav.sensing.logmap import pixel_sector_ring
from lognav.sensing.scan import ring_bounds

sector, ring = pixel_sector_ring()
bounds = ring_bounds()
print("| ring | distance (m) | pixels | sectors shown (of 48) |\n|---|---|---|---|")
for k in range(16):
    shown = np.unique(sector[ring == k])
    shown = shown[(shown >= 0) & (shown < 48)]
    print(f"| {k} | {bounds[k]:.2f}-{bounds[k + 1]:.2f} | {int((ring == k).sum())} | {len(shown)} |")
