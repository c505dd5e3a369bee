"""`lognav eval / reproduce / render`: JSON keys, files, clear errors, missing models marked, learned policies."""

import argparse
import json
import math

import pytest

from lognav.eval.commands import add_eval_commands
from lognav.eval.metrics import METRIC_KEYS
from lognav.eval.paper import METHODS


def run(argv) -> int:
    p = argparse.ArgumentParser(prog="lognav")
    add_eval_commands(p.add_subparsers(dest="cmd", required=True))
    args = p.parse_args(argv)
    return args.fn(args)


def tiny_checkpoint(path, method="angular"):
    """An untrained but valid lognav checkpoint (the smallest network: the angular 1D trunk)."""
    policy = pytest.importorskip("lognav.policy")
    import torch

    from lognav.policy.checkpoint import atomic_torch_save, model_record
    from lognav.sensing import get_encoder

    torch.manual_seed(0)
    model = policy.ActorCritic(method, get_encoder(method).frame_shape, 3)
    return atomic_torch_save(model_record(model), path)


def test_eval_json_has_every_key_and_is_reproducible(capsys):
    argv = ["eval", "--policy", "goal-seek", "--scenario", "cross", "corridor", "--episodes", "2", "--json"]
    argv += ["--seed", "3", "--no-progress"]
    assert run(argv) == 0
    first = capsys.readouterr().out
    r = json.loads(first)
    assert set(r) == {"cross", "corridor"}
    for m in r.values():
        assert set(m) == set(METRIC_KEYS)
        assert m["n_robot_episodes"] == 2 * (8 if m is r["cross"] else 6) and m["n_episodes"] == 2
    assert run(argv) == 0
    assert capsys.readouterr().out == first  # the same seed: identical metrics


def test_eval_markdown_and_files(tmp_path, capsys):
    argv = ["eval", "--policy", "orca", "--scenario", "cross", "--episodes", "1", "--out", str(tmp_path)]
    assert run(argv + ["--no-progress"]) == 0
    out = capsys.readouterr().out
    assert "| cross |" in out and "privileged" in out and "robot-episodes" in out
    assert (tmp_path / "cross_orca_trajectories.png").stat().st_size > 1000
    rows = (tmp_path / "eval_orca.csv").read_text().splitlines()
    assert rows[0].startswith("scenario,controller,Ar,") and rows[1].startswith("cross,orca,")
    j = json.loads((tmp_path / "eval_orca.json").read_text())
    assert j["privileged"] is True and set(j["metrics"]["cross"]) == set(METRIC_KEYS)


@pytest.mark.parametrize(
    "content, expect",
    [(None, "not found"), (b"this is not a checkpoint", "not a readable checkpoint"), ("dir", "directory")],
)
def test_missing_or_corrupt_checkpoint_is_a_clear_error(tmp_path, capsys, content, expect):
    path = tmp_path / "model.pt"
    if content == "dir":
        path.mkdir()
    elif content is not None:
        path.write_bytes(content)
    assert (
        run(["eval", "--policy", str(path), "--scenario", "cross", "--episodes", "1", "--no-progress"]) == 2
    )
    err = capsys.readouterr().err
    assert err.startswith("lognav: ") and str(path) in err and expect in err and "Traceback" not in err


def test_onnx_policy_without_deploy_says_which_issue(tmp_path, capsys):
    path = tmp_path / "model.onnx"
    path.write_bytes(b"\x08\x01")
    assert run(["eval", "--policy", str(path), "--scenario", "cross", "--episodes", "1"]) == 2
    err = capsys.readouterr().err
    assert str(path) in err and ("lognav.deploy" in err or "onnx" in err.lower())


def test_unknown_scenario_is_a_clear_error(capsys):
    assert run(["eval", "--policy", "orca", "--scenario", "nowhere", "--episodes", "1"]) == 2
    assert "nowhere" in capsys.readouterr().err


def test_learned_checkpoint_runs_through_the_same_runner(tmp_path, capsys):
    ckpt = tiny_checkpoint(tmp_path / "angular-test.pt")
    argv = [
        "eval",
        "--policy",
        str(ckpt),
        "--scenario",
        "cross",
        "--episodes",
        "1",
        "--json",
        "--no-progress",
    ]
    assert run(argv) == 0
    m = json.loads(capsys.readouterr().out)["cross"]
    assert m["n_robot_episodes"] == 8 and m["n_robot_steps"] > 0 and 0.0 <= m["Aav"] <= 0.9


def test_reproduce_marks_missing_models_and_runs_what_is_there(tmp_path, capsys):
    models = tmp_path / "models"
    models.mkdir()
    tiny_checkpoint(models / "angular-comb1.pt")
    (models / "angular-comb1.csv").write_text("epoch,EpRet,ReachRate\n1,-100,0.1\n2,-50,0.3\n3,10,0.5\n")
    (models / "logmap-comb2.pt").write_bytes(b"garbage")
    out = tmp_path / "out"
    assert (
        run(["reproduce", "--episodes", "1", "--models", str(models), "--out", str(out), "--no-progress"])
        == 0
    )
    text = capsys.readouterr().out
    assert "Missing models" in text and "ORCA (privileged)" in text
    j = json.loads((out / "table2.json").read_text())
    rows = j["rows"]
    missing = [m for m in j["missing"]]
    assert len(missing) == 2 * len(METHODS) - 1  # everything but angular-comb1
    assert any("logmap-comb2.pt (unloadable" in m for m in missing)
    ang = [r for r in rows if r["method"] == "angular map" and r["env"] != "Env. a"]
    assert len(ang) == 4 and all(r["Ar"] is not None and r["n_robot_episodes"] > 0 for r in ang)
    assert {r["paper_Ar"] for r in ang} == {0.885, 0.746, 0.600, 0.607}
    log_a = [r for r in rows if r["method"] == "logarithmic map" and r["env"] == "Env. a"]
    assert all(r["Ar"] is None and "unloadable" in r["note"] for r in log_a)
    pooled = [
        r for r in rows if r["scenario"] == "env_a_crowd+env_a_narrow" and r["method"].startswith("ORCA")
    ]
    assert len(pooled) == 1 and pooled[0]["n_robot_episodes"] == 12
    for name in ("table2.md", "table2.csv", "curves_comb1.png", "circle2_trajectories.png"):
        assert (out / name).stat().st_size > 100
    assert not (out / "curves_comb2.png").exists()


def test_training_curves_join_the_test_epochs_of_a_log_with_nans(tmp_path):
    """Fig. 4's ReachRate is logged every `eval_every` epochs and nan between; the curve keeps those points
    (a line through the nans drew an empty panel in every curves_<combo>.png before session 24)."""
    from lognav.eval.reproduce import curve_points, plot_training_curves, read_training_log

    rows = ["epoch,EpRet,ReachRate"] + [
        f"{e},{10 * e},{e / 100 if e % 20 == 0 else 'nan'}" for e in range(1, 61)
    ]
    (tmp_path / "logmap-comb1.csv").write_text("\n".join(rows) + "\n")
    cols = read_training_log(tmp_path / "logmap-comb1.csv")
    assert curve_points(cols, "ReachRate") == ([20.0, 40.0, 60.0], [0.2, 0.4, 0.6])
    assert len(curve_points(cols, "EpRet")[0]) == 60 and curve_points(cols, "missing") == ([], [])
    path, methods = plot_training_curves(tmp_path, "comb1", tmp_path / "curves.png")
    assert methods == ["logmap"] and path.stat().st_size > 1000


def test_table_ar_cell_carries_the_95_percent_half_width_when_there_is_one():
    from lognav.eval.report import ar_cell

    assert ar_cell(0.959, 0.008) == "0.959 ± 0.016"
    assert ar_cell(0.5, None) == ar_cell(0.5, math.nan) == "0.500"  # one episode, or a table2.json before it
    assert ar_cell(None, None) == "-"


def test_reproduce_table_does_not_depend_on_the_number_of_worker_processes(tmp_path):
    from lognav.eval.reproduce import reproduce

    models = tmp_path / "models"
    models.mkdir()
    tiny_checkpoint(models / "sensor-comb1.pt")
    kw = dict(episodes=1, models_dir=models, progress=False)
    one = reproduce(out=tmp_path / "one", workers=1, **kw)["rows"]
    two = reproduce(out=tmp_path / "two", workers=2, **kw)["rows"]
    assert json.dumps(one) == json.dumps(two)  # (NaN != NaN: compare the text)
    assert any(r["method"] == "sensor-level" and r["Ar"] is not None for r in one)
    kw["orca"] = False
    s1 = reproduce(out=tmp_path / "s1", workers=1, deterministic=False, **kw)["rows"]
    s2 = reproduce(out=tmp_path / "s2", workers=2, deterministic=False, **kw)["rows"]
    assert json.dumps(s1) == json.dumps(s2)  # sampled noise follows the episode, not the process
    no_orca = [r for r in one if not r["method"].startswith("ORCA")]
    learned = [(a, b) for a, b in zip(no_orca, s1, strict=True) if a["Ar"] is not None]
    assert learned and all(a["Aav"] != b["Aav"] for a, b in learned)
    assert json.loads((tmp_path / "s1" / "table2.json").read_text())["actions"] == "sampled"


def test_render_writes_a_gif_and_the_trajectory_png(tmp_path, capsys):
    gif = tmp_path / "run.gif"
    argv = ["render", "--policy", "goal-seek", "--scenario", "cross", "--seed", "1", "--out", str(gif)]
    assert run(argv + ["--frame-every", "10", "--rays", "0", "--no-progress"]) == 0
    assert gif.stat().st_size > 1000 and (tmp_path / "run_trajectories.png").stat().st_size > 1000
    assert "cross seed 1 (goal-seek)" in capsys.readouterr().out


def test_sampled_evaluation_repeats_differs_from_the_mean_and_is_seeded_per_episode(tmp_path, capsys):
    from lognav.eval.controllers import make_controller
    from lognav.eval.runner import evaluate

    ckpt = tiny_checkpoint(tmp_path / "angular-test.pt")
    base = ["eval", "--policy", str(ckpt), "--scenario", "cross", "--episodes", "2", "--json"]

    def metrics(*extra):
        assert run(base + ["--no-progress", *extra]) == 0
        return json.loads(capsys.readouterr().out)["cross"]

    mean, sampled = metrics(), metrics("--sampled")
    assert metrics("--sampled") == sampled  # the noise is seeded
    assert sampled["Aav"] != mean["Aav"]
    # episode 1 alone draws the same noise as episode 1 of two: the stream follows the episode's seed
    ctrl = make_controller(str(ckpt), deterministic=False)
    two = evaluate(ctrl, "cross", 2, 0, progress=False).records
    one = evaluate(ctrl, "cross", 1, 1, progress=False).records
    for key in ("abs_w_sum", "path_length", "finish_step"):
        assert (getattr(two[1], key) == getattr(one[0], key)).all(), key


def test_eval_accel_limits_equal_the_benchmark_worlds_and_refuse_bad_limits(tmp_path, capsys):
    from lognav.eval.controllers import make_controller
    from lognav.eval.runner import evaluate

    ckpt = tiny_checkpoint(tmp_path / "angular-test.pt")
    base = ["eval", "--policy", str(ckpt), "--scenario", "cross", "--episodes", "2", "--sampled"]
    assert run(base + ["--no-progress", "--json", "--accel-limits", "2", "3"]) == 0
    limited = json.loads(capsys.readouterr().out)["cross"]
    assert run(base + ["--no-progress", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["cross"]["Aav"] != limited["Aav"]
    ctrl = make_controller(str(ckpt), deterministic=False)
    direct = evaluate(ctrl, "cross", 2, 0, progress=False, world_options={"accel_limits": (2.0, 3.0)})
    assert direct.metrics["Aav"] == limited["Aav"]  # the flag builds benchmarks/accel_limits.py's worlds
    assert run(base + ["--no-progress", "--accel-limits", "2", "3"]) == 0
    assert "acceleration limited to 2 m/s^2 and 3 rad/s^2" in capsys.readouterr().out
    assert run(base + ["--no-progress", "--accel-limits", "2", "0"]) == 2
    assert "accel_limits must be two positive numbers" in capsys.readouterr().err


def test_sampled_controller_draws_from_the_episode_seed(tmp_path):
    """Per-episode noise: the same world seed gives the same sampled actions, another seed others."""
    pytest.importorskip("lognav.policy")
    import numpy as np

    from lognav.eval.controllers import LearnedController
    from lognav.policy import load_policy
    from lognav.sim import World

    ckpt = tiny_checkpoint(tmp_path / "a.pt")

    def first_actions(seed, deterministic=False):
        ctrl = LearnedController(load_policy(ckpt), "t", deterministic=deterministic)
        world = World.from_scenario("cross", seed=seed)
        ctrl.reset(world)
        return ctrl.act(world)

    a0, a0b, a1 = first_actions(0), first_actions(0), first_actions(1)
    m0 = first_actions(0, deterministic=True)
    assert np.array_equal(a0, a0b) and not np.array_equal(a0, m0)
    assert a0.shape == a1.shape == (8, 2) and not np.allclose(a0, a1)
    assert (a0[:, 0] >= 0).all() and (a0[:, 0] <= 0.6).all() and (np.abs(a0[:, 1]) <= 0.9).all()
