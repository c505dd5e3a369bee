"""Generalised advantage estimation over per-robot streams (Schulman et al. 2016).

Arrays are time-major `(T, N)` for one world: row t holds the robots' step t. A robot's stream ends at a
termination (arrival, collision: no bootstrap) or a truncation (time limit: bootstrap with the value of
the state it was cut in, `boot`); rows where a robot was not acting are `valid == False`.
"""

from __future__ import annotations

import numpy as np


def compute_gae(rew, val, valid, term, trunc, boot, last_val, gamma: float, lam: float):
    """Advantages and returns `(T, N)` float32 (both 0 where not valid).

    rew, val: `(T, N)` reward of step t and value of the state it was taken in; valid, term, trunc:
    `(T, N)` bool; boot: `(T, N)` value of the state after step t where trunc (else ignored);
    last_val: `(N,)` value of the state after the last row, for streams still going.
    """
    rew, val, boot = (np.asarray(a, dtype=np.float64) for a in (rew, val, boot))
    valid, term, trunc = (np.asarray(a, dtype=bool) for a in (valid, term, trunc))
    T, N = rew.shape
    adv = np.zeros((T, N))
    gae = np.zeros(N)
    next_val = np.asarray(last_val, dtype=np.float64).copy()
    for t in range(T - 1, -1, -1):
        nv = np.where(trunc[t], boot[t], next_val)
        nv = np.where(term[t], 0.0, nv)
        cont = ~(term[t] | trunc[t])
        delta = rew[t] + gamma * nv - val[t]
        gae = np.where(valid[t], delta + gamma * lam * cont * gae, 0.0)
        adv[t] = gae
        next_val = np.where(valid[t], val[t], next_val)
    return adv.astype(np.float32), np.where(valid, adv + val, 0.0).astype(np.float32)


def explained_variance(returns, values) -> float:
    """`1 - Var(returns - values) / Var(returns)` over a batch `(B,)`: how much of the return targets the
    critic predicted when the samples were collected (1: all, 0: no better than their mean, < 0: worse).
    NaN when the returns do not vary. Accepts arrays or tensors."""
    r = np.asarray(returns, dtype=np.float64)
    v = np.asarray(values, dtype=np.float64)
    var = r.var()
    return float(1.0 - (r - v).var() / var) if var > 0 else float("nan")
