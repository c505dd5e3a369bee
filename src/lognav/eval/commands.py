"""The evaluation subcommands of `lognav`: `eval`, `reproduce`, `render` (`add_eval_commands(subparsers)`).

Each subparser sets `fn=` to a function `(args) -> exit code`. A bad policy, checkpoint or scenario gives
one line `lognav: <message>` on stderr and exit code 2 (no traceback).
"""

from __future__ import annotations

import json
import os
import sys

THREADS_HELP = "torch threads for learned policies (0: leave torch's default); 1 is fastest on shared cores"
SAMPLED_HELP = (
    "sample each learned policy's action from its Gaussian (as in training; seeded per episode) "
    "instead of taking the mean"
)
GUARD_HELP = (
    "pass each learned policy's commands through the safety guard (lognav.sim.guard: keep w, lower v where "
    "the goal is inside the turning circle or the next 0.4 s would come within 0.02 m of a scan return; "
    "not the paper's method)"
)
POLICY_HELP = "a .pt checkpoint, an .onnx file, 'orca' (privileged baseline) or 'goal-seek' (scripted)"


def _fail(e: BaseException) -> int:
    msg = e.args[0] if isinstance(e, KeyError) and e.args else str(e)
    print(f"lognav: {msg}", file=sys.stderr)
    return 2


_USER_ERRORS = (ValueError, KeyError, NotImplementedError, OSError)


def cmd_eval(args) -> int:
    from lognav.eval.metrics import jsonable
    from lognav.eval.report import run_eval

    try:
        r = run_eval(
            args.policy,
            args.scenario,
            args.episodes,
            args.seed,
            args.out,
            progress=not args.no_progress,
            torch_threads=args.threads,
            deterministic=not args.sampled,
            guard=args.guard,
            accel_limits=args.accel_limits,
        )
    except _USER_ERRORS as e:
        return _fail(e)
    if args.json:
        print(json.dumps(jsonable(r["metrics"])))
    else:
        print(r["markdown"])
        for f in r["files"]:
            print(f"wrote {f}")
    return 0


def cmd_reproduce(args) -> int:
    from lognav.eval.reproduce import reproduce

    try:
        r = reproduce(
            episodes=args.episodes,
            out=args.out,
            models_dir=args.models,
            seed=args.seed,
            orca=not args.no_orca,
            progress=not args.no_progress,
            torch_threads=args.threads,
            workers=args.workers,
            deterministic=not args.sampled,
            guard=args.guard,
        )
    except _USER_ERRORS as e:
        return _fail(e)
    print(r["markdown"])
    for f in r["files"]:
        print(f"wrote {f}")
    return 0


def cmd_render(args) -> int:
    from lognav.eval.animate import render_episode

    try:
        r = render_episode(
            args.policy,
            args.scenario,
            args.seed,
            args.out,
            rays_of=args.rays,
            frame_every=args.frame_every,
            mp4=not args.no_mp4,
            progress=not args.no_progress,
            torch_threads=args.threads,
        )
    except _USER_ERRORS as e:
        return _fail(e)
    print(
        f"{r['scenario']} seed {r['seed']} ({r['controller']}): {r['steps']} steps: arrived {r['arrived']}, "
        f"collided {r['collided']}, timed out {r['timed_out']} of {r['robots']} robots"
    )
    for f in r["files"]:
        print(f"wrote {f}")
    if r["mp4_skipped"]:
        print("no MP4: imageio's ffmpeg plugin is not installed (pip install imageio-ffmpeg)")
    return 0


def add_eval_commands(subparsers) -> None:
    """Add `eval`, `reproduce` and `render` to an argparse subparsers object."""
    s = subparsers.add_parser(
        "eval",
        help="Ar / Aav / Atd and more of a policy on test scenarios (Markdown; CSV, JSON, PNG with --out)",
    )
    s.add_argument("--policy", required=True, help=POLICY_HELP)
    s.add_argument("--scenario", nargs="+", required=True, help="scenario names or YAML paths")
    s.add_argument("--episodes", type=int, default=50, help="episodes per scenario (seeds seed..seed+K-1)")
    s.add_argument("--seed", type=int, default=0, help="seed of the first episode")
    s.add_argument(
        "--json", action="store_true", help="print one JSON object {scenario: {Ar, Aav, Atd, ...}}"
    )
    s.add_argument("--out", default=None, help="directory for CSV, JSON and trajectory PNGs")
    s.add_argument("--no-progress", action="store_true", help="no progress bar")
    s.add_argument("--threads", type=int, default=1, help=THREADS_HELP)
    s.add_argument("--sampled", action="store_true", help=SAMPLED_HELP)
    s.add_argument("--guard", action="store_true", help=GUARD_HELP)
    s.add_argument(
        "--accel-limits",
        type=float,
        nargs=2,
        metavar=("A_V", "A_W"),
        default=None,
        help="limit each robot's acceleration (m/s^2, rad/s^2; the paper's simulator: 2 3); default: none, "
        "commands apply at once (Table II's worlds)",
    )
    s.set_defaults(fn=cmd_eval)

    s = subparsers.add_parser(
        "reproduce", help="Table II from the models in models/ and ORCA, beside the paper's numbers"
    )
    s.add_argument("--episodes", type=int, default=50, help="episodes per scenario (the paper: 50)")
    s.add_argument("--out", default="reproduce", help="output directory")
    s.add_argument("--models", default="models", help="directory of <method>-<combo>.pt and .csv files")
    s.add_argument("--seed", type=int, default=0)
    s.add_argument("--no-orca", action="store_true", help="skip the ORCA rows")
    s.add_argument("--sampled", action="store_true", help=SAMPLED_HELP)
    s.add_argument("--guard", action="store_true", help=GUARD_HELP + "; ORCA runs without it")
    s.add_argument("--no-progress", action="store_true", help="no progress bar")
    s.add_argument("--threads", type=int, default=1, help=THREADS_HELP)
    s.add_argument(
        "--workers",
        type=int,
        default=os.cpu_count() or 1,
        help="evaluation processes (default: one per core; the table does not depend on it)",
    )
    s.set_defaults(fn=cmd_reproduce)

    s = subparsers.add_parser("render", help="an animated episode of a policy: GIF (and MP4 with ffmpeg)")
    s.add_argument("--policy", required=True, help=POLICY_HELP)
    s.add_argument("--scenario", required=True, help="scenario name or YAML path")
    s.add_argument("--seed", type=int, default=0)
    s.add_argument("--out", default="run.gif", help="GIF path (an MP4 and a trajectory PNG go beside it)")
    s.add_argument("--rays", type=int, default=None, metavar="ROBOT", help="draw this robot's lidar rays")
    s.add_argument("--frame-every", type=int, default=2, help="draw every k-th step")
    s.add_argument("--no-mp4", action="store_true", help="GIF only")
    s.add_argument("--no-progress", action="store_true", help="no progress bar")
    s.add_argument("--threads", type=int, default=1, help=THREADS_HELP)
    s.set_defaults(fn=cmd_render)
