"""Scan-level encoders: down-sampling, normalised ranges, log-polar rings, uint8 map codes.

All functions are pure and vectorised over robots: they take ``(N, ...)`` arrays and return new arrays.
Ranges are metres; a reading ``>= max_range`` (or NaN) is a miss.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from ._conventions import (
    BLOCK,
    CODE_FREE,
    CODE_OBSTACLE,
    CODE_UNKNOWN,
    FREE,
    MAX_RANGE,
    N_RINGS,
    OBSTACLE,
    UNKNOWN,
)

_CODE_TO_VALUE = np.array([FREE, OBSTACLE, UNKNOWN], dtype=np.float32)
# index round(2 * value) -> code: 0.0 -> 0 (free), 0.5 -> 2 (unknown), 1.0 -> 1 (obstacle)
_TWICE_VALUE_TO_CODE = np.array([CODE_FREE, CODE_UNKNOWN, CODE_OBSTACLE], dtype=np.uint8)


def _as_scans(scans: np.ndarray) -> np.ndarray:
    scans = np.asarray(scans)
    if scans.ndim != 2:
        raise ValueError(f"scans must be (N, n_beams), got shape {scans.shape}")
    return scans


def downsample(scans: np.ndarray, block: int = BLOCK) -> np.ndarray:
    """Minimum of every ``block`` consecutive beams (the paper's o_ds).

    scans: ``(N, B)`` ranges in metres, ``B`` divisible by ``block`` (960 / 20 by default).
    Returns ``(N, B // block)`` float32 metres; sector ``s`` is the minimum of beams
    ``block*s .. block*s + block - 1``, so sectors keep the beam order (right to left).
    NaN beams are ignored (a sector that is all NaN gives inf, which the encoders read as a miss).
    """
    scans = _as_scans(scans)
    n, b = scans.shape
    if block <= 0 or b % block:
        raise ValueError(f"{b} beams cannot be split in blocks of {block}")
    blocks = scans.reshape(n, b // block, block)
    out = blocks.min(axis=2)
    if np.isnan(out).any():  # rare: keep the minimum of the valid beams
        out = np.where(np.isnan(blocks), np.inf, blocks).min(axis=2)
    return out.astype(np.float32, copy=False)


def normalise(ranges: np.ndarray, max_range: float = MAX_RANGE) -> np.ndarray:
    """Ranges in metres -> float32 in [0, 1] (``range / max_range``; misses, inf and NaN -> 1.0)."""
    r = np.asarray(ranges, dtype=np.float32)
    out = np.minimum(r, np.float32(max_range)) / np.float32(max_range)
    out = np.maximum(out, np.float32(0.0))
    np.copyto(out, np.float32(1.0), where=np.isnan(r))
    return out


def raw(scans: np.ndarray, max_range: float = MAX_RANGE) -> np.ndarray:
    """Sensor-level input (Fan et al. 2020): ``(N, 960)`` metres -> ``(N, 960)`` float32 in [0, 1]."""
    return normalise(_as_scans(scans), max_range)


def angular(scans: np.ndarray, block: int = BLOCK, max_range: float = MAX_RANGE) -> np.ndarray:
    """Angular ablation input: the ``(N, 48)`` down-sampled ranges, normalised to [0, 1], float32."""
    return normalise(downsample(scans, block), max_range)


@lru_cache(maxsize=16)
def ring_bounds(n_rings: int = N_RINGS, max_range: float = MAX_RANGE) -> np.ndarray:
    """Ring bounds ``f(g k)`` for k = 0..n_rings, metres, ``(n_rings + 1,)`` float64 (read-only).

    ``f(x) = e^x - 1`` and ``g = ln(max_range + 1) / n_rings``: ring k is ``[f(gk), f(g(k+1)))``.
    Computed with the scalar ``math.exp`` (bit-identical to evaluating the paper's formula per ring).
    For 48 rings and 6 m: 0, 0.0414, 0.0845, ..., 5.722, 6.000000000000001 (so every reading < 6 m
    falls in a ring).
    """
    g = math.log(max_range + 1.0) / n_rings
    b = np.array([math.exp(g * k) - 1.0 for k in range(n_rings + 1)], dtype=np.float64)
    b.setflags(write=False)
    return b


def ring_index(ranges: np.ndarray, n_rings: int = N_RINGS, max_range: float = MAX_RANGE) -> np.ndarray:
    """Ring containing each reading: the k with ``f(gk) <= d < f(g(k+1))``, as int64, same shape.

    A miss (``d >= max_range``, or NaN) gives ``n_rings`` (no ring: everything free). A reading at or
    beyond the last bound gives ``n_rings`` too; a negative reading gives ring 0.
    """
    d = np.asarray(ranges, dtype=np.float64)
    k = np.searchsorted(ring_bounds(n_rings, max_range), d, side="right") - 1
    np.clip(k, 0, n_rings, out=k)
    k[~(d < max_range)] = n_rings
    return k


@lru_cache(maxsize=16)
def _ring_table(n_rings: int) -> np.ndarray:
    """``(n_rings + 1, n_rings)`` float32: row k = rings of a sector whose reading is in ring k."""
    k = np.arange(n_rings + 1)[:, None]
    r = np.arange(n_rings)[None, :]
    t = np.where(r < k, FREE, np.where(r == k, OBSTACLE, UNKNOWN)).astype(np.float32)
    t.setflags(write=False)
    return t


@lru_cache(maxsize=16)
def _ring_code_table(n_rings: int) -> np.ndarray:
    t = to_codes(_ring_table(n_rings))
    t.setflags(write=False)
    return t


def log_polar_ring_codes(
    ranges48: np.ndarray, n_rings: int = N_RINGS, max_range: float = MAX_RANGE
) -> np.ndarray:
    """`log_polar_rings` as uint8 codes (0 free, 1 obstacle, 2 unknown), ``(N, S, n_rings)``."""
    ranges48 = np.asarray(ranges48)
    if ranges48.ndim != 2:
        raise ValueError(f"ranges48 must be (N, sectors), got shape {ranges48.shape}")
    return _ring_code_table(n_rings)[ring_index(ranges48, n_rings, max_range)]


def log_polar_rings(ranges48: np.ndarray, n_rings: int = N_RINGS, max_range: float = MAX_RANGE) -> np.ndarray:
    """Log-polar ring image of down-sampled ranges (paper, "Logarithmic map generation").

    ranges48: ``(N, S)`` metres (S = 48 sectors, right to left). Returns ``(N, S, n_rings)`` float32:
    row = sector, column = ring k with bounds ``[f(gk), f(g(k+1)))``, ``f(x) = e^x - 1``,
    ``g = ln(max_range + 1) / n_rings``. Per sector: 0.0 (free) for rings wholly below the reading,
    1.0 (obstacle) for the ring containing it, 0.5 (unknown) above it. A miss marks every ring 0.0.
    """
    ranges48 = np.asarray(ranges48)
    if ranges48.ndim != 2:
        raise ValueError(f"ranges48 must be (N, sectors), got shape {ranges48.shape}")
    return _ring_table(n_rings)[ring_index(ranges48, n_rings, max_range)]


def to_codes(maps: np.ndarray) -> np.ndarray:
    """Map values -> uint8 codes: 0.0 -> 0 (free), 1.0 -> 1 (obstacle), 0.5 -> 2 (unknown).

    ``maps`` must hold only those three values (log map, grid map, ring image); same shape returned.
    """
    m = np.asarray(maps, dtype=np.float32)
    twice = np.rint(m * np.float32(2.0)).astype(np.intp)
    return _TWICE_VALUE_TO_CODE[twice]


def from_codes(codes: np.ndarray) -> np.ndarray:
    """uint8 codes (0 free, 1 obstacle, 2 unknown) -> float32 map values (0.0, 1.0, 0.5)."""
    return _CODE_TO_VALUE.take(np.asarray(codes))
