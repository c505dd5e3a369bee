"""Resample a real lidar scan (any field of view, beam count, direction, inf/NaN readings) to the policy's.

The policy sees 960 beams at ``linspace(-pi/2, pi/2, 960)`` in the robot frame (beam 0 = right,
counter-clockwise positive, 0 = heading) with a 6.0 m range, where a miss reads exactly 6.0
(`lognav.sim.constants`). A real scan is a `sensor_msgs/LaserScan`-like sweep: ``ranges[j]`` at bearing
``angle_min + j * angle_increment`` (``angle_increment`` may be negative: a sweep that turns clockwise,
e.g. a lidar mounted upside down), over any field of view up to (and beyond) 360 degrees; bearings wrap
around modulo 2 pi (a 360-degree scan from 0 to 2 pi covers the front through its wrap).

Resampling rule, decided: **the minimum over the overlapping cells.** Every beam, real or policy,
stands for an angular cell of its own width centred on its bearing (real: ``|angle_increment|``;
policy: pi / 959). A policy beam reads the minimum of the valid real readings whose cells overlap its
cell (strict overlap, so cells that only touch at an edge do not count). Why the minimum and not the
nearest beam: a lidar denser than the policy's 0.19 degrees (or a thin obstacle seen by one real beam)
must not lose the obstacle between two policy bearings - the nearest-beam rule drops every real beam
that is not the closest to some policy bearing; the minimum keeps the closest surface in each
direction, which is also what the encoders do when they down-sample 20 beams to one sector (the
minimum). For a sparser lidar (e.g. 1 degree) each policy beam overlaps one or two real cells, so an
obstacle grows by at most half a real beam width on each side (conservative). When a real sweep
contains the policy's own bearings (same increment and phase) every policy beam overlaps exactly one
real cell and the policy's readings are reproduced bit for bit, whatever lies behind the robot.
Policy bearings that no real cell covers (outside the real field of view) read 6.0 ("no return"):
the policy cannot represent "unknown" per beam, and a 180-degree policy behind a narrower lidar should
be used with care (the Controller reports the covered fraction as ``coverage``).

Readings (REP 117, `sensor_msgs/LaserScan`):

* ``+inf`` - no return within the range: nothing there, reads as 6.0;
* ``-inf`` - an object closer than ``range_min`` (too close to measure): an obstacle at ``range_min``
  (conservative: the robot must not drive into what it is touching);
* ``NaN`` - an invalid measurement (no information): ignored; a policy beam whose overlapping real
  readings are all invalid reads 6.0 (the encoders have no per-beam "unknown");
* a finite reading below ``range_min`` (including the 0.0 many drivers write for "no echo") or above
  ``range_max`` - outside the sensor's valid band, invalid as NaN;
* a valid reading beyond the policy's 6.0 m (an 8 m or 12 m lidar) is a miss for the policy: 6.0.

A lidar whose ``range_max`` is below 6 m reports misses that the policy reads as "free up to 6 m"; the
space between its range and 6 m is then assumed free (use a lidar that reaches 6 m).
"""

from __future__ import annotations

import math

import numpy as np

from lognav.deploy.errors import DeployError
from lognav.sim.constants import BEAM_ANGLES, MAX_RANGE, N_BEAMS

POLICY_STEP = float(BEAM_ANGLES[1] - BEAM_ANGLES[0])
"""Bearing step of the policy's beams (pi / 959 rad, 0.1877 degrees)."""

_TWO_PI = 2.0 * math.pi
_EPS = 1e-9


def sanitize(ranges, range_min: float = 0.0, range_max: float = math.inf, max_range: float = MAX_RANGE):
    """Real readings -> float32 ranges for the minimum: invalid readings become ``max_range`` (ignored by
    the minimum), ``+inf`` and readings beyond ``max_range`` become ``max_range``, ``-inf`` becomes
    ``range_min`` (an obstacle too close to measure). Same shape as ``ranges``. See the module docstring.
    """
    r = np.asarray(ranges, dtype=np.float32)
    rmin = float(range_min) if math.isfinite(range_min) and range_min > 0 else 0.0
    rmax = float(range_max) if range_max > 0 and not math.isnan(range_max) else math.inf
    out = np.minimum(r, np.float32(max_range))  # NaN stays NaN, +inf -> max_range, -inf stays -inf
    # NaN, finite readings outside [range_min, range_max] (0.0 included when range_min > 0, and 0.0 when
    # range_min is 0: a zero range is a driver's "no echo"), all -> no information
    finite = np.isfinite(r)
    invalid = np.isnan(r) | (finite & ((r < rmin) | (r > rmax) | (r <= 0.0)))
    out[invalid] = np.float32(max_range)
    out[np.isneginf(r)] = np.float32(rmin)
    return out


class ScanResampler:
    """The overlap table of one real scan layout ``(n, angle_min, angle_increment)`` -> the policy's beams.

    ``resampler(ranges, range_min, range_max) -> (960,) float32`` metres in the policy's convention.
    The table (policy beam -> overlapping real beams, padded) is built once per layout; `resample`
    below caches resamplers by layout, so a driver whose layout never changes pays for it once.
    """

    def __init__(
        self,
        n: int,
        angle_min: float,
        angle_increment: float,
        policy_angles: np.ndarray = BEAM_ANGLES,
        max_range: float = MAX_RANGE,
    ):
        n = int(n)
        angle_min, inc = float(angle_min), float(angle_increment)
        if n < 1:
            raise DeployError("scan has no readings")
        if not (math.isfinite(angle_min) and math.isfinite(inc)) or (n > 1 and inc == 0.0):
            raise DeployError(
                f"scan angles are unusable: angle_min {angle_min}, angle_increment {inc} for {n} beams"
            )
        self.n, self.angle_min, self.angle_increment = n, angle_min, inc
        self.max_range = float(max_range)
        pol = np.asarray(policy_angles, dtype=np.float64)
        step = float(pol[1] - pol[0]) if pol.size > 1 else POLICY_STEP
        width = abs(inc) if n > 1 else step
        half = 0.5 * (width + step) - _EPS * max(1.0, width)
        # bearing of each real beam, wrapped into [pol0 - pi, pol0 + pi) so the policy fan is contiguous
        centre = 0.5 * (pol[0] + pol[-1])
        b = angle_min + inc * np.arange(n, dtype=np.float64)
        b = (b - centre + math.pi) % _TWO_PI - math.pi + centre
        # policy beams whose cell overlaps real cell j: |pol_i - b_j| < half; candidates with a margin of
        # one beam, then the exact test
        lo = np.maximum(np.floor((b - half - pol[0]) / step).astype(np.int64), 0)
        hi = np.minimum(np.ceil((b + half - pol[0]) / step).astype(np.int64), pol.size - 1)
        count = np.maximum(hi - lo + 1, 0)
        real = np.repeat(np.arange(n), count)
        pidx = np.repeat(lo, count) + (np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count))
        keep = np.abs(pol[pidx] - b[real]) < half
        real, pidx = real[keep], pidx[keep]
        per = np.bincount(pidx, minlength=pol.size)
        k = max(1, int(per.max()) if per.size else 1)
        order = np.argsort(pidx, kind="stable")
        pidx, real = pidx[order], real[order]
        slot = np.arange(pidx.size) - np.repeat(np.cumsum(per) - per, per)
        table = np.full((pol.size, k), n, dtype=np.intp)  # n: the sentinel column (max range)
        table[pidx, slot] = real
        self.table = table
        self.covered = per > 0
        """``(960,)`` bool: policy beams that some real cell overlaps (the rest read max range)."""
        self.coverage = float(self.covered.mean())
        """Fraction of the policy's bearings the real scan covers (1.0 for a 180- or 360-degree lidar)."""
        self._ext = np.empty(n + 1, dtype=np.float32)

    def __call__(self, ranges, range_min: float = 0.0, range_max: float = math.inf) -> np.ndarray:
        r = np.asarray(ranges)
        if r.shape != (self.n,):
            raise DeployError(f"scan has {r.size} readings, its layout says {self.n}")
        ext = self._ext
        ext[: self.n] = sanitize(r, range_min, range_max, self.max_range)
        ext[self.n] = self.max_range
        return ext[self.table].min(axis=1)


_CACHE: dict[tuple, ScanResampler] = {}


def resample(
    ranges, angle_min: float, angle_increment: float, range_max: float = math.inf, range_min: float = 0.0
) -> np.ndarray:
    """One real scan -> ``(960,)`` float32 metres at the policy's bearings (rules: module docstring)."""
    r = np.asarray(ranges)
    if r.ndim != 1:
        raise DeployError(f"ranges must be one scan (a 1-D sequence), got shape {r.shape}")
    key = (r.shape[0], float(angle_min), float(angle_increment))
    rs = _CACHE.get(key)
    if rs is None:
        if len(_CACHE) > 32:
            _CACHE.clear()
        rs = _CACHE[key] = ScanResampler(*key)
    return rs(r, range_min, range_max)


__all__ = ["N_BEAMS", "POLICY_STEP", "ScanResampler", "resample", "sanitize"]
