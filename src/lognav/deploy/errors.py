"""Errors of the deployment side (a bad ONNX file, a scan that cannot be read, ROS missing)."""

from __future__ import annotations

from lognav.errors import LognavError


class DeployError(LognavError, ValueError):
    """A deployment problem the user can fix; the message names the file or the input and the problem."""


class PolicyFileError(DeployError):
    """An ONNX policy file that is missing, unreadable, or not a lognav export (names the path)."""


class RosUnavailableError(DeployError):
    """rospy (ROS 1) cannot be imported; the message says how to install it."""
