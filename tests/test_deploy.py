"""Deployment without ROS: ONNX export vs torch, scan resampling, the Controller, the node's logic, CLI."""

from __future__ import annotations

import json
import math
import subprocess
import sys
import warnings

import numpy as np
import pytest
import torch

from lognav.cli import main as deploy_main
from lognav.deploy import (
    Controller,
    DeployError,
    PolicyFileError,
    ReactiveController,
    ScanResampler,
    load_onnx_policy,
    make_controller,
    resample,
)
from lognav.deploy.export import TOLERANCE, export_onnx, random_observations, torch_command
from lognav.deploy.lidars import Lidar
from lognav.deploy.ros_node import NavCore, NodeParams
from lognav.policy import ActorCritic, CheckpointError
from lognav.policy.checkpoint import atomic_torch_save, model_record
from lognav.policy.networks import METHODS
from lognav.sensing import BEAM_ANGLES, ENCODERS, ObservationBuilder, goal_features
from lognav.sim import World

STEP = float(BEAM_ANGLES[1] - BEAM_ANGLES[0])
SCENE = [
    {"shape": "circle", "center": [1.5, 0.6], "radius": 0.3},
    {"shape": "rectangle", "center": [2.5, -1.0], "size": [0.6, 0.4], "angle": 0.4},
    {"shape": "circle", "center": [0.8, -0.4], "radius": 0.08},  # thin, e.g. a table leg
    {"shape": "circle", "center": [-1.5, 0.3], "radius": 0.4},  # behind the robot
    {"shape": "polygon", "vertices": [[0.5, 2.0], [1.5, 1.8], [1.0, 2.6]]},
]


def _model(method: str, seed: int = 0) -> ActorCritic:
    """An untrained network whose head is large enough that the outputs span the clip range."""
    torch.manual_seed(seed)
    m = ActorCritic(method, ENCODERS[method].frame_shape, 3)
    torch.nn.init.normal_(m.actor.head.weight, 0.0, 0.5)
    torch.nn.init.normal_(m.actor.head.bias, 0.0, 0.5)
    return m.eval()


@pytest.fixture(scope="module")
def logmap_export(tmp_path_factory):
    d = tmp_path_factory.mktemp("deploy")
    model = _model("logmap")
    ckpt = atomic_torch_save(model_record(model), d / "logmap.pt")
    r = export_onnx(ckpt, d / "logmap.onnx")
    return model, ckpt, d / "logmap.onnx", r


@pytest.fixture
def scene_world(world_factory):
    return world_factory([[0.0, 0.0, 0.3]], [[4.0, 1.0]], obstacles=SCENE)


# -- export ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("method", METHODS)
def test_onnx_matches_torch(tmp_path, method):
    model = _model(method, seed=1)
    r = export_onnx(model, tmp_path / f"{method}.onnx")
    assert r["max_abs_diff_command"] <= TOLERANCE and r["max_abs_diff_raw"] <= TOLERANCE
    pol = load_onnx_policy(tmp_path / f"{method}.onnx")
    assert (pol.method, pol.n_frames, pol.frame_shape) == (method, 3, ENCODERS[method].frame_shape)
    frames, goal = random_observations(model, 64, np.random.default_rng(5))
    cmd, raw = pol.run_raw(frames, goal)
    ref_cmd, ref_raw = torch_command(model, frames, goal)
    assert np.abs(cmd - ref_cmd).max() <= TOLERANCE and np.abs(raw - ref_raw).max() <= TOLERANCE
    # the outputs exercise both sides of the clip, and the command honours the limits
    assert (np.abs(raw) > 1).any() and (np.abs(raw) < 1).any()
    assert cmd[:, 0].min() >= 0 and cmd[:, 0].max() <= 0.6 and np.abs(cmd[:, 1]).max() <= 0.9


def test_export_metadata_and_cli(logmap_export, tmp_path, capsys):
    model, ckpt, path, r = logmap_export
    meta = load_onnx_policy(path).metadata
    assert meta["lognav_format"] == "lognav-onnx-v1" and meta["method"] == "logmap"
    assert meta["frame_shape"] == [48, 48] and meta["n_frames"] == 3 and meta["channels"] == [16, 32, 64]
    assert meta["encoder"]["n_beams"] == 960 and meta["encoder"]["max_range"] == 6.0
    assert meta["encoder"]["angle_min"] == pytest.approx(-math.pi / 2)
    assert meta["action"]["v_max"] == 0.6 and meta["action"]["w_max"] == 0.9
    assert "clip" in meta["action"]["mapping"] and meta["dt"] == 0.1 and meta["goal_tolerance"] == 0.3
    assert meta["source"]["checkpoint"] == str(ckpt)
    assert deploy_main(["export", "--policy", str(ckpt), "--out", str(tmp_path / "p.onnx")]) == 0
    out = capsys.readouterr().out
    assert "wrote" in out and "max |diff| command" in out
    # bad inputs: one clear message naming the file, exit 2 from the CLI
    assert deploy_main(["export", "--policy", str(tmp_path / "missing.pt"), "--out", "x.onnx"]) == 2
    assert "missing.pt: checkpoint not found" in capsys.readouterr().err
    (tmp_path / "junk.pt").write_bytes(b"not a checkpoint")
    with pytest.raises(CheckpointError, match="junk.pt"):
        export_onnx(tmp_path / "junk.pt", tmp_path / "junk.onnx")
    assert not (tmp_path / "junk.onnx").exists()


def test_bad_onnx_files(tmp_path):
    with pytest.raises(PolicyFileError, match="nope.onnx: ONNX policy not found"):
        Controller(tmp_path / "nope.onnx")
    (tmp_path / "junk.onnx").write_bytes(b"\x00garbage")
    with pytest.raises(PolicyFileError, match="junk.onnx: not a readable ONNX model"):
        Controller(tmp_path / "junk.onnx")
    foreign = tmp_path / "foreign.onnx"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the TorchScript exporter's deprecation notice
        torch.onnx.export(torch.nn.Linear(3, 2), (torch.zeros(1, 3),), str(foreign), dynamo=False)
    with pytest.raises(PolicyFileError, match="foreign.onnx: not a lognav policy export"):
        load_onnx_policy(foreign)
    with pytest.raises(DeployError, match="export it first"):
        make_controller(tmp_path / "model.pt")


# -- scan resampling ---------------------------------------------------------------------------------
def _fans(world: World, max_range: float = 8.0) -> np.ndarray:
    """A 1918-beam 360-degree scan of robot 0 at bearings -pi/2 + k pi/959 (the policy's bearings in
    front), cast exactly with the simulator's ray caster."""
    from lognav.sim.lidar import cast_scans

    geo = world.geometry()
    p = world.poses[0]
    poses = np.array([p, p + [0.0, 0.0, math.pi]])
    f = cast_scans(
        poses, geo.circles, geo.segments, geo.discs, np.array([0, 0]), max_range, None, world.walls.shape[0]
    )
    return np.concatenate([f[0], f[1, 1:-1]])


def test_resample_reproduces_the_policy_scan(scene_world):
    native = scene_world.scans[0]
    full = _fans(scene_world)
    assert full.shape == (1918,)
    assert np.array_equal(resample(native, -math.pi / 2, STEP, 6.0), native)
    # 360 degrees, 8 m: the rear half (an obstacle behind) does not leak into the front
    assert np.array_equal(resample(full, -math.pi / 2, STEP, 8.0), native)
    # the same sweep starting at 0 (wrap-around), and reversed (negative increment)
    k = 479  # beam at bearing -pi/2 + 479 pi/959 ~ 0
    rolled = np.roll(full, -k)
    assert np.array_equal(resample(rolled, -math.pi / 2 + k * STEP, STEP, 8.0), native)
    assert np.array_equal(resample(rolled, -math.pi / 2 + k * STEP + 2 * math.pi, STEP, 8.0), native)
    rev = full[::-1]
    assert np.array_equal(resample(rev, -math.pi / 2 + 1917 * STEP, -STEP, 8.0), native)


def test_resample_min_rule_coverage_and_readings():
    # a dense lidar (4 real beams per policy beam): one real beam sees a thin obstacle, the minimum keeps it
    n = 4 * 960
    inc = math.pi / n
    r = np.full(n, np.inf)
    r[1234] = 1.0
    out = resample(r, -math.pi / 2 + inc / 2, inc, 10.0)
    assert out.min() == 1.0 and 1 <= (out == 1.0).sum() <= 2
    # a 90-degree lidar covers the middle half; the policy bearings it does not see read 6.0
    rs = ScanResampler(240, -math.pi / 4, math.pi / 2 / 239)
    assert 0.49 < rs.coverage < 0.52
    out = rs(np.full(240, 2.0))
    assert (out[rs.covered] == 2.0).all() and (out[~rs.covered] == 6.0).all()
    assert abs(BEAM_ANGLES[rs.covered]).max() <= math.pi / 4 + STEP
    # REP 117 readings on the policy's own layout
    r = np.full(960, 3.0, np.float32)
    r[10:20] = np.nan  # invalid: no information -> 6.0
    r[30:40] = np.inf  # no return -> 6.0
    r[50:60] = -np.inf  # too close -> range_min
    r[70:80] = 0.0  # a driver's "no echo" -> 6.0
    r[90:100] = 0.01  # below range_min -> invalid -> 6.0
    r[110:120] = 7.5  # a valid 7.5 m return of an 8 m lidar: a miss for the 6 m policy
    r[130:140] = 9.0  # beyond range_max: invalid -> 6.0
    out = resample(r, -math.pi / 2, STEP, 8.0, range_min=0.05)
    for sl, want in [
        (slice(10, 20), 6.0),
        (slice(30, 40), 6.0),
        (slice(50, 60), 0.05),
        (slice(70, 80), 6.0),
        (slice(90, 100), 6.0),
        (slice(110, 120), 6.0),
        (slice(130, 140), 6.0),
        (slice(200, 900), 3.0),
    ]:
        assert np.allclose(out[sl], want), sl
    # a NaN among valid readings of a coarse (1 degree) lidar: policy beams that also overlap a valid
    # neighbour take it; those whose cell lies wholly in the NaN beam's cell read 6.0 (a dropout is a miss,
    # as the simulator's lidar dropout trains it)
    coarse = np.full(180, 2.5)
    coarse[90] = np.nan
    out = resample(coarse, -math.pi / 2, math.pi / 179, 8.0)
    holes = np.flatnonzero(out != 2.5)
    assert 1 <= holes.size <= 5 and (out[holes] == 6.0).all()
    assert abs(BEAM_ANGLES[holes].mean() - (-math.pi / 2 + 90 * math.pi / 179)) < STEP
    with pytest.raises(DeployError, match="5 readings"):
        ScanResampler(4, 0.0, 0.1)(np.ones(5))
    with pytest.raises(DeployError, match="angle_increment 0.0"):
        resample(np.ones(10), 0.0, 0.0, 8.0)


def test_sim_360_lidar_matches_the_simulator(scene_world):
    lid = Lidar("360")
    s = lid.scans(scene_world)[0]
    assert s.shape == (959,) and lid.angle_min > -math.pi and lid.angle_max < math.pi + 1e-9
    bearings = lid.angle_min + lid.angle_increment * np.arange(959)
    native = scene_world.scans[0]
    for j in np.flatnonzero(np.abs(bearings) <= math.pi / 2 + 1e-9):
        i = int(round((bearings[j] + math.pi / 2) / STEP))
        want = native[i] if native[i] < 6.0 else None
        if want is None:
            assert s[j] >= 6.0
        else:
            assert s[j] == pytest.approx(want, abs=1e-5)
    assert np.isinf(s).any() and (s[np.abs(bearings) > 2.5] < 3.0).any()  # sees the obstacle behind


# -- Controller --------------------------------------------------------------------------------------
def test_controller_360_and_180_give_the_same_action(logmap_export, scene_world):
    _, _, path, _ = logmap_export
    goal = goal_features(scene_world.poses, scene_world.goals)[0, :2]
    native = scene_world.scans[0]
    full = _fans(scene_world)
    a = Controller(path)
    b = Controller(path)
    c = Controller(path)
    for t in range(3):  # through the frame history
        scan = native if t != 1 else np.minimum(native, 2.0)
        full_t = full if t != 1 else np.minimum(full, 2.0)
        va = a.act(scan, -math.pi / 2, STEP, 6.0, goal)
        vb = b.act(full_t, -math.pi / 2, STEP, 8.0, goal)
        vc = c.act(full_t[::-1], -math.pi / 2 + 1917 * STEP, -STEP, 8.0, goal)
        assert va == vb == vc
    # an RPLidar-like 360-degree, 959-beam, 8 m sweep and its front half (a 180-degree lidar of the same
    # resolution) see the same scene: the same action, bit for bit
    lid = Lidar("360")
    sweep = lid.scans(scene_world)[0]
    bearings = lid.angle_min + lid.angle_increment * np.arange(959)
    front = np.flatnonzero(np.abs(bearings) <= math.pi / 2 + lid.angle_increment)
    d, e = Controller(path), Controller(path)
    vd = d.act(sweep, lid.angle_min, lid.angle_increment, 8.0, goal)
    ve = e.act(sweep[front], bearings[front[0]], lid.angle_increment, 8.0, goal)
    assert vd == ve
    # and what it sees is the simulator's map, up to the coarser resolution
    assert (d.last_frames[-1] == a.encoder.encode(native[None])[0]).mean() > 0.97


def test_controller_matches_the_torch_policy_and_handles_bad_readings(logmap_export, scene_world):
    model, ckpt, path, _ = logmap_export
    from lognav.policy import load_policy

    ref = load_policy(ckpt)
    builder = ObservationBuilder("logmap", 1)
    ctl = Controller(path)
    w = scene_world
    for t in range(5):
        obs = builder.reset(w.scans, w.poses, w.goals) if t == 0 else builder(w.scans, w.poses, w.goals)
        want = ref.act(obs)[0]
        g = goal_features(w.poses, w.goals)[0, :2]
        got = ctl.act(w.scans[0], -math.pi / 2, STEP, 6.0, g)
        assert np.abs(np.array(got) - want).max() <= TOLERANCE
        assert np.array_equal(ctl.last_frames, obs["frames"][0])
        w.step(np.array([got]))
    # the evaluator's interface (lognav.eval loads .onnx files with load_onnx_policy): batched, and
    # stochastic with the exported log-std exactly as Policy.act samples
    obs = builder(w.scans, w.poses, w.goals)
    pol = load_onnx_policy(path)
    assert np.abs(pol.act(obs) - ref.act(obs)).max() <= TOLERANCE
    a = pol.act(obs, deterministic=False, rng=np.random.default_rng(3))
    b = ref.act(obs, deterministic=False, rng=np.random.default_rng(3))
    assert np.abs(a - b).max() <= TOLERANCE
    # NaN / inf / -inf / zeros: a finite command within the limits
    rng = np.random.default_rng(0)
    r = rng.uniform(0.3, 7.0, 720).astype(np.float32)
    r[rng.random(720) < 0.2] = np.nan
    r[rng.random(720) < 0.2] = np.inf
    r[rng.random(720) < 0.05] = 0.0
    r[5] = -np.inf
    ctl.reset()
    v, om = ctl.act(r, -math.pi, 2 * math.pi / 720, 8.0, (3.0, -1.0), range_min=0.15)
    assert math.isfinite(v) and math.isfinite(om) and 0 <= v <= 0.6 and abs(om) <= 0.9
    v, om = ctl.act(np.full(720, np.nan), -math.pi, 2 * math.pi / 720, 8.0, (3.0, -1.0))
    assert math.isfinite(v) and math.isfinite(om)
    with pytest.raises(DeployError, match="goal must be finite"):
        ctl.act(r, -math.pi, 2 * math.pi / 720, 8.0, (np.nan, 1.0))


def test_goal_frames_travel_from_checkpoint_to_onnx_and_controller(tmp_path, scene_world):
    """A policy with 3 stacked goal vectors (session 42 trial): the checkpoint, the export, the ONNX
    metadata and the controller's history agree with the simulator's ObservationBuilder step for step."""
    from lognav.policy import load_policy
    from lognav.policy.checkpoint import build_model

    torch.manual_seed(1)
    model = ActorCritic("logmap", ENCODERS["logmap"].frame_shape, 3, goal_frames=3).eval()
    torch.nn.init.normal_(model.actor.head.weight, 0.0, 0.5)
    rec = model_record(model)
    assert rec["goal_frames"] == 3 and build_model(rec).goal_frames == 3
    old = {k: v for k, v in rec.items() if k != "goal_frames"}  # a checkpoint from before session 42
    with pytest.raises(RuntimeError, match="size mismatch"):
        build_model(old)  # read as goal_frames 1: fc2 takes 512 + 3 inputs, these weights 512 + 9
    ckpt = atomic_torch_save(rec, tmp_path / "g3.pt")
    r = export_onnx(ckpt, tmp_path / "g3.onnx")
    assert r["max_abs_diff_command"] <= TOLERANCE
    pol = load_onnx_policy(tmp_path / "g3.onnx")
    assert pol.goal_frames == 3 and pol.metadata["goal_frames"] == 3
    ref, ctl = load_policy(ckpt), Controller(pol)
    builder = ObservationBuilder("logmap", 1, 3, goal_frames=3)
    w = scene_world
    for t in range(5):
        obs = builder.reset(w.scans, w.poses, w.goals) if t == 0 else builder(w.scans, w.poses, w.goals)
        assert obs["goal"].shape == (1, 9)
        got = ctl.act(w.scans[0], -math.pi / 2, STEP, 6.0, goal_features(w.poses, w.goals)[0, :2])
        np.testing.assert_allclose(ctl.last_goal, obs["goal"][0], atol=1e-6)
        assert np.abs(np.array(got) - ref.act(obs)[0]).max() <= TOLERANCE
        w.step(np.array([got]))


def test_a_one_goal_export_carries_no_goal_frames_key(logmap_export):
    """Exports of goal_frames 1 (every shipped model) are what they were before the option existed."""
    _, _, path, _ = logmap_export
    pol = load_onnx_policy(path)
    assert "goal_frames" not in pol.metadata and pol.goal_frames == 1


def test_controller_history_and_goal_stop(logmap_export):
    _, _, path, _ = logmap_export
    ctl = Controller(path)
    a = np.full(960, np.inf)
    b = a.copy()
    b[400:560] = 1.0
    ctl.reset()
    ctl.act(a, -math.pi / 2, STEP, 6.0, (3.0, 0.0))
    f = ctl.last_frames
    assert f.shape == (3, 48, 48) and (f[0] == f[1]).all() and (f[1] == f[2]).all()
    ctl.act(b, -math.pi / 2, STEP, 6.0, (3.0, 0.0))
    f = ctl.last_frames
    assert (f[0] == f[1]).all() and not (f[1] == f[2]).all()
    assert ctl.act(b, -math.pi / 2, STEP, 6.0, (0.2, 0.1)) == (0.0, 0.0) and ctl.arrived
    assert ctl.act(b, -math.pi / 2, STEP, 6.0, (3.0, 0.0)) == (0.0, 0.0)  # latched until reset
    ctl.reset()
    assert ctl.act(b, -math.pi / 2, STEP, 6.0, (3.0, 0.0)) != (0.0, 0.0)
    assert (ctl.last_frames[0] == ctl.last_frames[2]).all()  # reset refilled the history


def test_tanh_mean_squash_travels_from_checkpoint_to_onnx(tmp_path):
    from lognav.policy.checkpoint import build_model

    model = ActorCritic("logmap", ENCODERS["logmap"].frame_shape, 3, mean_squash="tanh")
    rec = model_record(model)
    assert build_model(rec).mean_squash == "tanh"
    old = {k: v for k, v in rec.items() if k != "mean_squash"}  # a checkpoint from before session 27
    assert build_model(old).mean_squash == "none"
    torch.nn.init.normal_(model.actor.head.weight, 0.0, 1.0)  # means far past the box before the tanh
    r = export_onnx(model, tmp_path / "tanh.onnx")
    assert r["max_abs_diff_command"] <= TOLERANCE and r["max_abs_diff_raw"] <= TOLERANCE
    frames, goal = random_observations(model, 64, np.random.default_rng(5))
    _, raw = load_onnx_policy(tmp_path / "tanh.onnx").run_raw(frames, goal)
    assert np.abs(raw).max() <= 1.0


def test_frame_stride_travels_from_checkpoint_to_onnx_and_controller(tmp_path):
    from lognav.policy.checkpoint import build_model

    model = _model("logmap")
    model.frame_stride = 2
    rec = model_record(model)
    assert build_model(rec).frame_stride == 2
    old = {k: v for k, v in rec.items() if k != "frame_stride"}  # a checkpoint from before session 8
    assert build_model(old).frame_stride == 1
    export_onnx(atomic_torch_save(rec, tmp_path / "s2.pt"), tmp_path / "s2.onnx")
    assert load_onnx_policy(tmp_path / "s2.onnx").metadata["frame_stride"] == 2
    ctl = Controller(tmp_path / "s2.onnx")
    assert ctl.frame_stride == 2
    scans = [np.full(960, np.inf), np.full(960, np.inf), np.full(960, np.inf)]
    scans[1][400:560], scans[2][400:560] = 1.0, 2.0
    for s in scans:
        ctl.act(s, -math.pi / 2, STEP, 6.0, (3.0, 0.0))
    f = ctl.last_frames  # steps 0, 1, 2 with stride 2: the stack shows steps 0, 0, 2
    assert (f[0] == f[1]).all() and not (f[1] == f[2]).all()
    enc = ENCODERS["logmap"].encode
    np.testing.assert_array_equal(f[2], enc(scans[2][None])[0])
    np.testing.assert_array_equal(f[1], enc(scans[0][None])[0])


def test_deploy_does_not_import_torch(logmap_export):
    _, _, path, _ = logmap_export
    code = (
        "import sys, math, numpy as np\n"
        "import lognav.deploy as d\n"
        f"c = d.Controller({str(path)!r})\n"
        "v, w = c.act(np.full(360, np.inf), -math.pi, math.pi / 180, 8.0, (2.0, 0.0))\n"
        "bad = sorted(m for m in sys.modules if m.split('.')[0] in ('torch', 'rospy'))\n"
        "print(bad)\n"
        "assert not bad, bad\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]


def test_scripted_controllers_in_real_static():
    """The references behind the node interface: goal-seek drives straight into the boxes of real_static;
    the reactive controller, fed the scan exactly as the node feeds it, reaches the goal."""
    out = {}
    for spec in ("goal-seek", "reactive"):
        w = World.from_scenario("real_static", seed=0)
        ctl = make_controller(spec)
        ctl.reset()
        while not w.done:
            g = goal_features(w.poses, w.goals)[0, :2]
            w.step(np.array([ctl.act(w.scans[0], -math.pi / 2, STEP, 6.0, g)]))
        out[spec] = (bool(w.arrived[0]), bool(w.collided[0]), w.t)
    assert out["goal-seek"][1], out
    assert out["reactive"][0] and not out["reactive"][1] and out["reactive"][2] < 25, out
    assert isinstance(make_controller("reactive"), ReactiveController)


# -- the node's logic (no ROS) -----------------------------------------------------------------------
def test_nav_core_states():
    core = NavCore(make_controller("reactive"), NodeParams(scan_timeout=0.5, odom_timeout=0.5))
    scan = (np.full(960, np.inf), -math.pi / 2, STEP, 0.0, 6.0)
    assert core.tick(0.0) == (0.0, 0.0, "no_goal")
    core.on_goal(3.0, 0.0, 0.0, "odom")
    assert core.tick(0.1)[2] == "no_scan"
    core.on_scan(*scan, t=0.1)
    assert core.tick(0.15)[2] == "no_odom"
    core.on_odom(0.0, 0.0, 0.0, 0.15, "odom")
    v, w, s = core.tick(0.2)
    assert s == "driving" and 0 < v <= 0.6 and abs(w) <= 0.9
    assert core.tick(0.7) == (0.0, 0.0, "stale_scan")  # last scan at 0.1
    core.on_scan(*scan, t=0.7)
    assert core.tick(0.75) == (0.0, 0.0, "stale_odom")  # last odometry at 0.15
    core.on_odom(0.0, 0.0, 0.0, 0.75, "odom")
    assert core.tick(0.8)[2] == "driving"
    # the goal in the robot frame: robot at (2, 1) facing +y, goal (3, 0) in odom -> 1 m right, 1 m behind
    core.on_odom(2.0, 1.0, math.pi / 2, 0.8, "odom")
    assert core.goal_in_robot_frame() == pytest.approx((-1.0, -1.0))
    core.on_odom(2.9, 0.1, 0.0, 0.85, "odom")
    assert core.tick(0.9) == (0.0, 0.0, "arrived")
    core.on_odom(2.0, 0.0, 0.0, 0.95, "odom")  # pushed away: stays stopped until a new goal
    assert core.tick(1.0) == (0.0, 0.0, "arrived")
    core.on_goal(4.0, 0.0, 1.0, "map")
    assert core.tick(1.05)[2] == "goal_frame"
    core.on_goal(4.0, 0.0, 1.1, "/odom")
    v, w, s = core.tick(1.1)
    assert s == "driving" and v > 0 and core.commands == 3


def test_bench_deploy_runs(logmap_export, capsys):
    from lognav.deploy.commands import bench_deploy

    _, _, path, _ = logmap_export
    r = bench_deploy(json=True, policy=str(path), iters=200)
    printed = json.loads(capsys.readouterr().out)
    assert printed["act"]["median_ms"] == r["act"]["median_ms"]
    assert r["method"] == "logmap" and 0 < r["act"]["median_ms"] < 20  # the target (0.5 ms) is in the bench
