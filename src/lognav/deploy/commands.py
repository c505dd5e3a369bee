"""Command-line entry points of the deployment side: `add_deploy_commands(subparsers)` adds ``export``,
``ros-node`` and ``ros-sim`` to the ``lognav`` parser; `bench_deploy` is ``lognav bench deploy``."""

from __future__ import annotations

from lognav.deploy.bench import bench_deploy  # noqa: F401  (re-exported for `lognav bench deploy`)

POLICY_HELP = "an .onnx export (lognav export), or 'reactive' / 'goal-seek' (scripted references)"


def _cmd_export(args) -> int:
    from lognav.deploy.export import TOLERANCE, export_onnx

    r = export_onnx(args.policy, args.out, verify=not args.no_verify, seed=args.seed)
    print(
        f"wrote {r['path']} ({r['method']}, {r['n_frames']} frames of {tuple(r['frame_shape'])}, "
        f"{r['bytes'] / 1e6:.2f} MB)"
    )
    if "max_abs_diff_command" in r:
        print(
            f"ONNX Runtime vs torch: max |diff| command {r['max_abs_diff_command']:.2e}, raw mean "
            f"{r['max_abs_diff_raw']:.2e} (tolerance {TOLERANCE:.0e})"
        )
    return 0


def _cmd_ros_node(args) -> int:
    from lognav.deploy.ros_node import run_node

    cli = {
        "policy": args.policy,
        "rate": args.rate,
        "scan_timeout": args.scan_timeout,
        "odom_timeout": args.odom_timeout,
        "goal_tolerance": args.goal_tolerance,
        "lidar_yaw": args.lidar_yaw,
        "max_v": args.max_v,
        "max_w": args.max_w,
        "threads": args.threads,
        "guard": args.guard,
        "guard_accel": args.guard_accel,
    }
    return run_node(cli, args.ros_args, name=args.name)


def _cmd_ros_sim(args) -> int:
    from lognav.deploy.ros_sim import run_sim

    r = run_sim(
        args.scenario,
        args.seed,
        lidar=args.lidar,
        publish_goal=not args.no_goal,
        cmd_timeout=args.cmd_timeout,
        max_time=args.max_time,
        start_timeout=args.start_timeout,
        result=args.result,
        ros_args=args.ros_args,
        name=args.name,
    )
    return 0 if r["reason"] in ("done", "max_time") else 1


def add_deploy_commands(sub) -> None:
    """Add ``export``, ``ros-node`` and ``ros-sim`` to an argparse subparsers object."""
    s = sub.add_parser("export", help="export a policy checkpoint to ONNX (command output, metadata)")
    s.add_argument("--policy", required=True, help="a .pt checkpoint (training or shipped)")
    s.add_argument("--out", required=True, help="the .onnx file to write")
    s.add_argument("--seed", type=int, default=0, help="seed of the random observations of the check")
    s.add_argument("--no-verify", action="store_true", help="skip the ONNX Runtime vs torch check")
    s.set_defaults(fn=_cmd_export)

    ros_help = "ROS arguments: remappings (scan:=/base_scan), private params (_rate:=5), __name:=..."
    s = sub.add_parser(
        "ros-node",
        help="ROS 1 node: /scan, /odom, /move_base_simple/goal -> /cmd_vel",
        description="Flags override the node's private ROS params (~policy, ~rate, ...) when given.",
    )
    s.add_argument("--policy", help=POLICY_HELP + " (default: the ROS param ~policy)")
    s.add_argument("--rate", type=float, help="control rate in Hz (default 10 = 1 / dt of training)")
    s.add_argument("--scan-timeout", type=float, help="stop when the last scan is older (s, default 0.5)")
    s.add_argument("--odom-timeout", type=float, help="stop when odometry is older (s, default 0.5)")
    s.add_argument("--goal-tolerance", type=float, help="arrival radius (m, default: the policy's, 0.3)")
    s.add_argument("--lidar-yaw", type=float, help="lidar mounting yaw relative to the base (rad)")
    s.add_argument("--max-v", type=float, help="clamp v below the policy's limit (m/s)")
    s.add_argument("--max-w", type=float, help="clamp |w| below the policy's limit (rad/s)")
    s.add_argument("--threads", type=int, help="ONNX Runtime threads (default 1)")
    s.add_argument(
        "--no-guard",
        dest="guard",
        action="store_const",
        const=False,
        default=None,
        help="send the policy's command as it is (default: the safety guard lowers v before a scan return)",
    )
    s.add_argument(
        "--guard-accel",
        type=float,
        nargs=2,
        metavar=("A_V", "A_W"),
        help="the base's acceleration limits (m/s^2, rad/s^2): the guard checks each command as the base will "
        "run it from the measured velocity (default: the base follows commands within a control period)",
    )
    s.add_argument("--name", default="lognav_controller", help="ROS node name")
    s.add_argument("ros_args", nargs="*", help=ros_help)
    s.set_defaults(fn=_cmd_ros_node)

    s = sub.add_parser(
        "ros-sim", help="sim in the loop: a simulated robot's /scan and /odom over ROS, driven by /cmd_vel"
    )
    s.add_argument("--scenario", default="real_static", help="scenario name or YAML path")
    s.add_argument("--seed", type=int, default=0)
    s.add_argument(
        "--lidar",
        choices=["policy", "360"],
        default="policy",
        help="policy: the simulator's 180-degree 960-beam 6 m fan; 360: a 360-degree 959-beam 8 m sweep",
    )
    s.add_argument("--no-goal", action="store_true", help="do not publish the goal (send your own)")
    s.add_argument("--cmd-timeout", type=float, default=0.5, help="a command older than this is zero (s)")
    s.add_argument("--max-time", type=float, help="stop after this much simulated time (s)")
    s.add_argument("--start-timeout", type=float, default=60.0, help="give up when no command comes (s)")
    s.add_argument("--result", help="also write the result JSON here")
    s.add_argument("--name", default="lognav_sim", help="ROS node name")
    s.add_argument("ros_args", nargs="*", help=ros_help)
    s.set_defaults(fn=_cmd_ros_sim)
