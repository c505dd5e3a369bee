"""How does a policy answer a robot coming head on, in Env. e's corridor and in the open? (session 41)

    python benchmarks/oncoming_probe.py models/logmap-comb1.pt models/sensor-comb1.pt
    python benchmarks/oncoming_probe.py --json OUT.json RUN/best.pt ...

Open loop: the robots do not follow the policy. Robot A drives straight along +x at 0.6 m/s from x = -3.2 m
towards a goal 6.4 m ahead; in the `with` sites robot B drives straight at it from x = +3.2 m (head on,
closing at 1.2 m/s), in the `alone` sites there is no B. Sites: `corridor` (Env. e's corridor: 1.2 m wide,
x in [-1.5, 1.5], mouth walls to |y| = 2 m; A is inside it once B is 3.4 m away) and `open` (no
obstacles), 14 m apart (beyond the 6 m lidar). At every step A's observation (3-frame stack, goal) goes
through the policy and its mean action (v m/s, w rad/s) is recorded against the centre distance d to B.

The answer to B is the difference `with - alone` at the same step: `dv` (negative: A slows for B) and
`dw = |w_with - w_alone|` (how hard A turns away for B; the side is a free choice, B is exactly ahead).
Reported at d = 3, 2, 1.5, 1 and 0.7 m (the step nearest each; contact at 0.34 m), with `mean_dw_1_3` (dw
averaged over d in [1, 3] m) and the `brake distance`: the largest d at which A's commanded v in the site
with B is below half of its v alone (none: it never brakes by half). `--traces` adds every step's actions.

`--figure PNG` draws what A's encoders see of B (the same for every policy: the robots are driven open
loop): A's log map and grid map at d = 3, 2 and 1 m, in the corridor and in the open, each titled with the
number of pixels that differ from A's map alone (what B changes), and A's raw scan.
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from lognav.eval.controllers import make_controller
from lognav.scenarios.schema import Scenario
from lognav.sim.world import World

SPEED = 0.6  # m/s, both robots
LEG = 3.2  # m from the site's centre to each start
SPACING = 14.0
HALF_LENGTH, HALF_WIDTH, MOUTH = 1.5, 0.6, 2.0  # corridor.yaml geometry (m)
DISTANCES = (3.0, 2.0, 1.5, 1.0, 0.7)
SITES = ("corridor", "open")
STOP_AT = 0.45  # m centre distance: stop before contact


def probe_world() -> tuple[World, dict[tuple[str, str], int]]:
    """The world and `{(site, "with" | "alone"): robot index of A}`; B of a `with` site is A's index + 1."""
    starts, goals, walls, index = [], [], [], {}
    for k, (site, case) in enumerate((s, c) for s in SITES for c in ("with", "alone")):
        ox = k * SPACING
        index[(site, case)] = len(starts)
        starts.append((ox - LEG, 0.0, 0.0))
        goals.append((ox + LEG, 0.0))
        if case == "with":
            starts.append((ox + LEG, 0.0, float(np.pi)))
            goals.append((ox - LEG, 0.0))
        if site == "corridor":
            for s in (1, -1):
                walls.append([ox - HALF_LENGTH, s * HALF_WIDTH, ox + HALF_LENGTH, s * HALF_WIDTH])
                for e in (1, -1):
                    walls.append([ox + e * HALF_LENGTH, s * HALF_WIDTH, ox + e * HALF_LENGTH, s * MOUTH])
    scenario = Scenario.model_validate(
        {
            "name": "oncoming_probe",
            "time_limit": 20.0,
            "bounds": [-5.0, -5.0, 3 * SPACING + 5.0, 5.0],
            "walls": walls,
            "robots": {"placement": "fixed", "starts": starts, "goals": goals, "min_goal_distance": 0.0},
        }
    )
    return World(scenario, seed=0), index


def drive(world: World, index: dict, on_step) -> None:
    """Drive every robot of a fresh `world` (`probe_world`) straight at SPEED, calling `on_step(d)` before each
    step with `{site: centre distance A-B}`, until a pair comes within STOP_AT or the episode ends."""
    forced = np.tile([SPEED, 0.0], (world.n, 1))
    a = np.array([index[(s, "with")] for s in SITES])  # A of each site; B is a + 1
    while True:
        d = dict(
            zip(
                SITES,
                np.linalg.norm(world.poses[a, :2] - world.poses[a + 1, :2], axis=1).tolist(),
                strict=True,
            )
        )
        if min(d.values()) < STOP_AT or world.done:
            return
        on_step(d)
        world.step(forced)


def probe(policy: str, traces: bool = False) -> dict:
    """One policy's record: per site, the numbers at DISTANCES, the brake distance, the mean |dw| over
    d in [1, 3] m, and with `traces` A's mean actions at every step (lists against d)."""
    ctl = make_controller(policy, deterministic=True)
    world, index = probe_world()
    trace = {site: {"d": [], "v_with": [], "w_with": [], "v_alone": [], "w_alone": []} for site in SITES}
    ctl.reset(world)

    def record(d: dict) -> None:
        act = ctl.act(world)  # (N, 2) the policy's mean (v, w); the robots are driven straight
        for site in SITES:
            a, alone = index[(site, "with")], index[(site, "alone")]
            t = trace[site]
            t["d"].append(d[site])
            t["v_with"].append(float(act[a, 0]))
            t["w_with"].append(float(act[a, 1]))
            t["v_alone"].append(float(act[alone, 0]))
            t["w_alone"].append(float(act[alone, 1]))

    drive(world, index, record)
    out = {"policy": policy}
    for site in SITES:
        t = {k: np.asarray(v) for k, v in trace[site].items()}
        at = {}
        for dist in DISTANCES:
            i = int(np.abs(t["d"] - dist).argmin())
            at[f"{dist:g}"] = {
                "v_with": float(t["v_with"][i]),
                "v_alone": float(t["v_alone"][i]),
                "dv": float(t["v_with"][i] - t["v_alone"][i]),
                "w_with": float(t["w_with"][i]),
                "w_alone": float(t["w_alone"][i]),
                "dw": float(abs(t["w_with"][i] - t["w_alone"][i])),
            }
        braking = t["v_with"] < 0.5 * t["v_alone"]
        window = (t["d"] >= 1.0) & (t["d"] <= 3.0)
        out[site] = {
            "at": at,
            "brake_distance": float(t["d"][braking].max()) if braking.any() else None,
            "mean_dw_1_3": float(np.abs(t["w_with"] - t["w_alone"])[window].mean()),
        }
        if traces:
            out[site]["trace"] = {k: [round(float(x), 4) for x in v] for k, v in t.items()}
    return out


FIGURE_DISTANCES = (3.0, 2.0, 1.0)


def figure(path: str) -> None:
    """Draw robot A's log map and grid map at FIGURE_DISTANCES from B, per site, and its raw scans."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from lognav.sensing import BEAM_ANGLES, get_encoder

    world, index = probe_world()
    scans = {}

    def record(d: dict) -> None:
        for site in SITES:
            for dist in FIGURE_DISTANCES:
                key = (site, dist)
                gap = abs(d[site] - dist)
                if key not in scans or gap < scans[key][0]:
                    both = world.scans[[index[(site, "with")], index[(site, "alone")]]].copy()
                    scans[key] = (gap, d[site], both)  # (2, 960): A with B, A alone

    drive(world, index, record)
    encoders = {m: get_encoder(m) for m in ("logmap", "gridmap")}
    cols = len(FIGURE_DISTANCES)
    fig, axes = plt.subplots(5, cols, figsize=(3.2 * cols, 15.5))
    for c, dist in enumerate(FIGURE_DISTANCES):
        for r, (method, site) in enumerate((m, s) for m in encoders for s in SITES):
            _, d, both = scans[(site, dist)]
            img, alone = encoders[method].encode(both)
            ax = axes[r, c]
            ax.imshow(img, cmap="gray_r", vmin=0.0, vmax=1.0, interpolation="nearest")
            changed = int((img != alone).sum())
            ax.set_title(f"{method}, {site}, B at {d:.2f} m: {changed} px", fontsize=9)
            ax.set_xticks([])
            ax.set_yticks([])
        ax = axes[4, c]
        for site, style in zip(SITES, ("-", "--"), strict=True):
            _, d, both = scans[(site, dist)]
            ax.plot(np.degrees(BEAM_ANGLES), both[0], style, lw=0.8, label=f"{site} ({d:.2f} m)")
        ax.set_xlabel("bearing (deg, + = left)")
        ax.set_ylabel("range (m)")
        ax.set_ylim(0, 6.2)
        ax.legend(fontsize=7)
        ax.set_title("raw scan (sensor-level input)", fontsize=9)
    fig.suptitle(
        "What robot A sees of robot B coming head on (heading up; px: pixels that B changes)", fontsize=10
    )
    fig.tight_layout()
    fig.savefig(path, dpi=90)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("policies", nargs="+")
    ap.add_argument("--json", help="write the records here (a list, one per policy)")
    ap.add_argument("--figure", help="also draw the encoders' view of B here (PNG)")
    ap.add_argument("--traces", action="store_true", help="keep every step's actions in the JSON")
    args = ap.parse_args()
    if args.figure:
        figure(args.figure)
    head = " | ".join(f"{s} dv / dw at {d:g} m" for s in SITES for d in (2.0, 1.0))
    print(f"| policy | {head} | corridor / open brake distance (m) |")
    print("|---|" + "---|" * 5)
    rows = []
    for p in args.policies:
        r = probe(p, args.traces)
        rows.append(r)
        cells = " | ".join(
            f"{r[s]['at'][f'{d:g}']['dv']:+.2f} / {r[s]['at'][f'{d:g}']['dw']:.2f}"
            for s in SITES
            for d in (2.0, 1.0)
        )
        brakes = " / ".join(
            "-" if r[s]["brake_distance"] is None else f"{r[s]['brake_distance']:.2f}" for s in SITES
        )
        print(f"| {p} | {cells} | {brakes} |", flush=True)
        if args.json:
            with open(args.json, "w") as f:
                json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
