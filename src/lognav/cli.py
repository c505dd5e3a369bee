"""The `lognav` command: scenarios, demo, train, ship, average, eval, reproduce, render, export, ros-node,
ros-sim, bench."""

from __future__ import annotations

import argparse
import json
import sys


def _cmd_scenarios(args) -> int:
    from lognav.scenarios.schema import available_scenarios, load_scenario

    rows = [load_scenario(n) for n in available_scenarios()]
    print(f"{'name':22s} {'robots':>6s} {'obstacles':>9s} {'time limit':>10s}  description")
    for sc in rows:
        print(f"{sc.name:22s} {sc.n_robots:6d} {sc.n_obstacles:9d} {sc.time_limit:9.0f}s  {sc.description}")
    return 0


def _cmd_demo(args) -> int:
    from pathlib import Path

    from lognav.eval.animate import render_episode

    r = render_episode(
        "goal-seek", args.scenario, args.seed, Path(args.out) / f"{args.scenario}_goal-seek.gif"
    )
    print(
        f"{r['scenario']} seed {r['seed']}: goal-seek controller, {r['steps']} steps: arrived {r['arrived']}, "
        f"collided {r['collided']}, timed out {r['timed_out']} of {r['robots']} robots"
    )
    print("\n".join(f"wrote {f}" for f in r["files"]))
    return 0


def _cmd_bench(args) -> int:
    if args.what == "sim":
        from lognav.sim.bench import bench_sim, format_bench

        r = bench_sim(args.scenario, args.steps, args.seed)
        print(json.dumps(r) if args.json else format_bench(r))
    elif args.what == "sensing":
        from lognav.sensing.bench import run

        run(as_json=args.json)
    elif args.what == "deploy":
        from lognav.deploy.commands import bench_deploy

        bench_deploy(json=args.json)
    elif args.what == "train":
        from lognav.train.bench import DEFAULT_CONFIG, bench_train, format_bench

        r = bench_train(args.config or DEFAULT_CONFIG, args.epochs, args.workers)
        if not args.compare_bf16:
            print(json.dumps(r) if args.json else format_bench(r))
        else:  # side by side in one run: fp32 (above), then bf16 autocast in the update
            b = bench_train(args.config or DEFAULT_CONFIG, args.epochs, args.workers, bf16=True)
            ratio = r["t_update"] / b["t_update"]
            if args.json:
                print(json.dumps({"fp32": r, "bf16": b, "update_speedup_bf16": ratio}))
            else:
                print(f"{format_bench(r)}\n{format_bench(b)}\n  bf16 update speed-up: {ratio:.2f}x")
    return 0


def _cmd_train(args) -> int:
    from lognav.train import Trainer, load_config

    overrides = {
        "epochs": args.epochs,
        "workers": args.workers,
        "backend": args.backend,
        "address": args.address,
        "bf16": True if args.bf16 else None,
        "device": args.device,
    }
    if args.resume:
        if args.seed is not None:
            raise SystemExit("lognav train: --seed starts a new run; a resumed run keeps its seed")
        trainer = Trainer.resume(args.resume, **overrides)
        print(f"resuming {args.resume} at epoch {trainer.epoch}")
    else:
        if not args.config:
            raise SystemExit("lognav train: give --config FILE or --resume RUN_DIR")
        cfg = load_config(args.config, **overrides, seed=args.seed)
        out = args.out or f"runs/{cfg.name}"
        trainer = Trainer(cfg, out)
        print(f"training {cfg.name} ({cfg.method}) into {out}")
    from lognav.machine import describe, machine_info

    print(f"on {describe(machine_info())}")
    row = trainer.train(minutes=args.minutes, progress=not args.no_progress)
    print(f"done: epoch {row.get('epoch', trainer.epoch)}, best test reach rate {trainer.best_reach:.3f}")
    return 0


def _cmd_render_obs(args) -> int:
    from lognav.sensing.figure import render_obs

    print(f"wrote {render_obs(args.scenario, args.seed, args.robot, args.out)}")
    return 0


def _cmd_ship(args) -> int:
    from lognav.ship import ship

    for run in args.run_dir:
        r = ship(run, args.models, args.table, export=not args.no_onnx)
        print(
            f"{r['name']}: best epoch {r['best_epoch']} of {r['epochs']} (test reach {r['best_reach']:.3f})"
        )
        print("\n".join(f"  wrote {f}" for f in r["files"]))
    return 0


def _cmd_pick(args) -> int:
    from lognav.ship import PICK_LATE_FROM, pick_run

    chosen, scores = pick_run(args.run_dir)
    if args.path_only:
        print(chosen.run)
        return 0
    print(f"| run | seed | best test reach (epoch) | mean test reach from epoch {PICK_LATE_FROM} | pick |")
    print("|---|---|---|---|---|")
    for s in scores:
        mark = "**pick**" if s is chosen else ""
        print(f"| {s.run} | {s.seed} | {s.best_reach:.3f} ({s.best_epoch}) | {s.late_reach:.3f} | {mark} |")
    print(f"\npick: {chosen.run} (ship it with `lognav ship {chosen.run}`)")
    return 0


def _cmd_cards(args) -> int:
    from lognav.ship import refresh_card_evaluation

    for card in args.cards:
        print(f"wrote {refresh_card_evaluation(card, args.table)}")
    return 0


def _cmd_average(args) -> int:
    from lognav.policy.checkpoint import atomic_torch_save, average_checkpoints

    rec = average_checkpoints(args.checkpoints)
    atomic_torch_save(rec, args.out)
    epochs = ", ".join(str(a["epoch"]) for a in rec["averaged_from"])
    print(f"wrote {args.out}: the mean of {len(args.checkpoints)} {rec['method']} policies (epochs {epochs})")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="lognav", description=__doc__)
    sub = p.add_subparsers(dest="cmd", required=True)

    s = sub.add_parser("scenarios", help="list the shipped scenarios")
    s.set_defaults(fn=_cmd_scenarios)

    s = sub.add_parser("demo", help="scripted goal-seek episode: writes a GIF and a trajectory PNG")
    s.add_argument("--scenario", default="circle2", help="scenario name or YAML path")
    s.add_argument("--seed", type=int, default=0)
    s.add_argument("--out", default="demo", help="output directory")
    s.set_defaults(fn=_cmd_demo)

    s = sub.add_parser("train", help="train a policy with PPO/DPPO from a config file")
    s.add_argument("--config", help="configs/<method>-<combo>.yaml")
    s.add_argument("--out", help="run directory (default runs/<name>)")
    s.add_argument("--epochs", type=int, help="train until this many epochs in total")
    s.add_argument("--workers", type=int, help="rollout worker processes (0: in the learner process)")
    s.add_argument("--backend", choices=["local", "ray"])
    s.add_argument("--address", help="Ray cluster address (with --backend ray)")
    s.add_argument(
        "--resume", metavar="RUN_DIR", help="continue the run in RUN_DIR from its latest checkpoint"
    )
    s.add_argument("--bf16", action="store_true", help="bfloat16 autocast in the PPO update (faster on CPU)")
    s.add_argument("--seed", type=int, help="override the config's seed (a new run only)")
    s.add_argument(
        "--device", choices=["cpu", "cuda"], help="where the PPO update runs (workers stay on CPU)"
    )
    s.add_argument(
        "--minutes", type=float, help="also stop after this many minutes (checkpointed; --resume goes on)"
    )
    s.add_argument(
        "--no-progress", action="store_true", help="no progress bars (for logs; RUN/log.csv has every epoch)"
    )
    s.set_defaults(fn=_cmd_train)

    s = sub.add_parser("ship", help="a run's best checkpoint -> models/<name>.{pt,onnx,csv,png,md}")
    s.add_argument("run_dir", nargs="+", help="training run directories (runs/<name>)")
    s.add_argument("--models", default="models", help="output directory")
    s.add_argument(
        "--table",
        action="append",
        help="a `lognav reproduce` table2.json: its rows go into the model card (repeat for several)",
    )
    s.add_argument("--no-onnx", action="store_true", help="skip the ONNX export")
    s.set_defaults(fn=_cmd_ship)

    s = sub.add_parser(
        "pick",
        help="the best of several seeds of one recipe by the in-training test (highest best test reach)",
    )
    s.add_argument("run_dir", nargs="+", help="training run directories of one config, seeds apart")
    s.add_argument("--path-only", action="store_true", help="print only the pick's run directory")
    s.set_defaults(fn=_cmd_pick)

    s = sub.add_parser(
        "cards", help="rewrite the evaluation section of shipped model cards from reproduce tables"
    )
    s.add_argument("cards", nargs="+", help="model cards (models/<method>-<combo>.md)")
    s.add_argument(
        "--table", action="append", required=True, help="a `lognav reproduce` table2.json (repeatable)"
    )
    s.set_defaults(fn=_cmd_cards)

    from lognav.deploy.commands import add_deploy_commands
    from lognav.eval.commands import add_eval_commands

    add_eval_commands(sub)
    add_deploy_commands(sub)

    s = sub.add_parser("average", help="the weight average of checkpoints of one run (e.g. RUN/tested/*.pt)")
    s.add_argument("checkpoints", nargs="+", help=".pt checkpoints of one architecture")
    s.add_argument("--out", required=True, help="the averaged policy (.pt, actor only)")
    s.set_defaults(fn=_cmd_average)

    s = sub.add_parser("bench", help="speed benchmarks (steps/s, maps/s, training samples/s)")
    s.add_argument("what", choices=["sim", "sensing", "train", "deploy"])
    s.add_argument("--config", help="(train) config to time, default configs/logmap-comb1.yaml")
    s.add_argument("--epochs", type=int, default=3, help="(train) epochs to run")
    s.add_argument("--workers", type=int, help="(train) override the config's workers")
    s.add_argument(
        "--compare-bf16", action="store_true", help="(train) also time bf16 autocast, side by side"
    )
    s.add_argument("--scenario", default="circle2", help="(sim) scenario name or YAML path")
    s.add_argument("--steps", type=int, default=5000, help="(sim) timed steps")
    s.add_argument("--seed", type=int, default=0)
    s.add_argument("--json", action="store_true", help="print one JSON object")
    s.set_defaults(fn=_cmd_bench)

    s = sub.add_parser("render-obs", help="Fig. 1: a robot's raw scan, grid map and log map side by side")
    s.add_argument("--scenario", default="crowd")
    s.add_argument("--seed", type=int, default=0)
    s.add_argument("--robot", type=int, default=0)
    s.add_argument("--out", default="fig1.png")
    s.set_defaults(fn=_cmd_render_obs)
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    from lognav.errors import LognavError

    try:
        return args.fn(args)
    except LognavError as e:
        print(f"lognav: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
