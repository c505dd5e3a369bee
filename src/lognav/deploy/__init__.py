"""Deployment: ONNX export, a framework-free `Controller` (scan + goal -> v, w), and ROS 1 nodes.

Run time (no torch): `Controller`, `OnnxPolicy` / `load_onnx_policy`, `resample` (any lidar -> the
policy's 960 beams). Export (needs torch, imported on first use): `export_onnx`. ROS 1 (rospy from
Debian's packages, imported on first use): `lognav.deploy.ros_node.run_node`,
`lognav.deploy.ros_sim.run_sim`. Command line: `lognav export`, `lognav ros-node`, `lognav ros-sim`,
`lognav bench deploy` (added to the `lognav` parser by `lognav.deploy.commands`).
"""

from lognav.deploy.controller import (
    Controller,
    GoalSeekController,
    ReactiveController,
    ScanController,
    make_controller,
)
from lognav.deploy.errors import DeployError, PolicyFileError, RosUnavailableError
from lognav.deploy.onnx_policy import FORMAT, OnnxPolicy, load_onnx_policy
from lognav.deploy.scan import ScanResampler, resample, sanitize

__all__ = [
    "FORMAT",
    "Controller",
    "DeployError",
    "GoalSeekController",
    "OnnxPolicy",
    "PolicyFileError",
    "ReactiveController",
    "RosUnavailableError",
    "ScanController",
    "ScanResampler",
    "export_onnx",
    "load_onnx_policy",
    "make_controller",
    "resample",
    "sanitize",
]


def __getattr__(name):
    if name == "export_onnx":  # imports torch: only when asked for
        from lognav.deploy.export import export_onnx

        return export_onnx
    raise AttributeError(f"module 'lognav.deploy' has no attribute {name!r}")
