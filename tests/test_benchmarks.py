"""The analysis scripts under benchmarks/ that the README tells people to run."""

import csv
import importlib.util
from pathlib import Path

import pytest
from conftest import TINY_TRAIN as TINY

from lognav.train import Trainer
from lognav.train.config import validate_config

ROOT = Path(__file__).resolve().parents[1]


def load_script(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "benchmarks" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def variant_world(tmp_path, scenario: dict, seed: int):
    """The World of a scenario dict written by a benchmark script (as YAML under tmp_path), reset with seed."""
    import yaml

    from lognav.sim import World

    path = tmp_path / f"{scenario['name']}.yaml"
    path.write_text(yaml.safe_dump(scenario))
    return World.from_scenario(path, seed=seed)


def same_episode(tmp_path, scenario: dict, base_name: str, seed: int = 3):
    """`(base, variant)` Worlds, asserting that the variant at its reference value is `base_name` itself."""
    import numpy as np

    from lognav.sim import World

    base, variant = World.from_scenario(base_name, seed=seed), variant_world(tmp_path, scenario, seed)
    np.testing.assert_array_equal(variant.walls, base.walls)
    np.testing.assert_array_equal(variant.poses, base.poses)  # the same episode
    np.testing.assert_array_equal(variant.circles, base.circles)
    return base, variant


def test_checkpoint_sweep_evaluates_each_tested_checkpoint_once_and_plots(tmp_path, monkeypatch):
    sweep_mod = load_script("checkpoint_sweep")
    run = tmp_path / "run"
    Trainer(validate_config({"name": "tiny", **TINY, "epochs": 2}), run).train(progress=False)
    out = tmp_path / "sweep"
    rows = sweep_mod.sweep(run, ["real_static"], 1, out)
    with open(run / "log.csv", newline="") as f:
        log = list(csv.DictReader(f))
    assert [r["epoch"] for r in rows] == [1, 2]
    assert [r["test_reach"] for r in rows] == [float(r["ReachRate"]) for r in log]
    assert [r["wall_min"] for r in rows] == [float(r["wall_time"]) / 60 for r in log]
    assert all(0.0 <= r["real_static_Ar"] <= 1.0 for r in rows)
    assert sorted(p.name for p in out.glob("*.json")) == ["epoch_0001.json", "epoch_0002.json"]

    def no_eval(*a, **k):
        raise AssertionError("a cached checkpoint was evaluated again")

    monkeypatch.setattr("lognav.eval.report.run_eval", no_eval)
    assert sweep_mod.sweep(run, ["real_static"], 1, out) == rows  # from the cache
    sweep_mod.plot(rows, ["real_static"], "tiny", out / "sweep.png")
    sweep_mod.write_csv(out / "sweep.csv", rows)
    sweep_mod.compare([out, out], "real_static_Ar", tmp_path / "cmp.png")
    assert (out / "sweep.png").stat().st_size > 0 and (tmp_path / "cmp.png").stat().st_size > 0

    # time to train: the earliest checkpoint at the threshold, re-scored on fresh episodes
    rows_by_ar = [{**r, "real_static_Ar": ar} for r, ar in zip(rows, [0.5, 0.95], strict=True)]
    assert sweep_mod.first_reaching(rows_by_ar, "real_static", 0.9)["epoch"] == 2
    assert sweep_mod.first_reaching(rows_by_ar, "real_static", 0.4)["epoch"] == 1
    assert sweep_mod.first_reaching(rows_by_ar, "real_static", 0.99) is None
    monkeypatch.undo()
    t = sweep_mod.time_to_reach(run, rows_by_ar, "real_static", 0.9, 1, 7, out)
    fresh = out / "epoch_0002.seed7.json"
    assert fresh.is_file()  # scored on seed 7, cached beside the sweep's files
    assert t["epoch"] == 2 and t["wall_min"] == rows[1]["wall_min"] and t["sweep_Ar"] == 0.95
    assert t["fresh_Ar"] == sweep_mod.json.loads(fresh.read_text())["real_static"]["Ar"]
    assert t["met"] == (t["fresh_Ar"] >= 0.9)
    none = sweep_mod.time_to_reach(run, rows_by_ar, "real_static", 0.99, 1, 7, out)
    assert none["epoch"] is None and none["met"] is False


def test_checkpoint_sweep_names_a_run_without_tested_checkpoints(tmp_path):
    sweep_mod = load_script("checkpoint_sweep")
    (tmp_path / "log.csv").write_text("epoch,ReachRate\n")
    with pytest.raises(SystemExit, match="no epoch_"):
        sweep_mod.sweep(tmp_path, ["real_static"], 1, tmp_path / "out")


def test_corridor_failures_zones_and_counts():
    mod = load_script("corridor_failures")
    # started in the left room (x < 0): zones of some final positions
    assert mod.zone([-2.0, 1.2], -3.0) == "mouth"  # beside the opening, behind the wall face
    assert mod.zone([-2.0, 0.3], -3.0) == "start room"  # in front of the opening itself
    assert mod.zone([-4.0, 1.2], -3.0) == "start room"
    assert mod.zone([0.5, 0.1], -3.0) == "corridor"
    assert mod.zone([2.0, 1.2], -3.0) == "goal room"
    assert mod.zone([2.0, 1.2], 3.0) == "mouth"  # the same point for a robot from the right room
    counts = mod.failures("goal-seek", episodes=1, threads=1)
    assert counts[("all", "")] == 6
    failed = sum(v for (outcome, _), v in counts.items() if outcome in ("timeout", "collision"))
    standing = sum(v for (outcome, _), v in counts.items() if outcome == "standing")
    timeouts = sum(v for (outcome, _), v in counts.items() if outcome == "timeout")
    assert 0 <= standing <= timeouts <= failed <= 6


def test_corridor_width_variants_move_only_the_corridor_walls(tmp_path):
    import numpy as np

    mod = load_script("corridor_width")
    base, _ = same_episode(tmp_path, mod.corridor_yaml(1.2), "corridor")
    w20 = variant_world(tmp_path, mod.corridor_yaml(2.0), seed=3)
    moved = np.abs(w20.walls - base.walls) > 0
    assert moved.sum() == 8 and np.all(np.abs(w20.walls[moved]) == 1.0)  # 8 wall ends, from +-0.6 to +-1.0
    assert np.all(np.abs(base.walls[moved]) == 0.6)
    np.testing.assert_array_equal(w20.goals, base.goals)
    assert mod.label("runs/a/best.pt") == "a-best" and mod.label("models/logmap-comb1.pt") == "logmap-comb1"
    with pytest.raises(SystemExit, match="share a name"):
        mod.measure(["runs/a/best.pt", "other/a/best.pt"], [1.2], 1, tmp_path / "out")


def test_path_lengths_per_scenario_bounds():
    import numpy as np

    from lognav.sim import World
    from lognav.sim.constants import GOAL_TOLERANCE

    def straight(scenario: str) -> np.ndarray:
        """Start-goal straight lines minus the goal tolerance over episodes 0 and 1."""
        w = World.from_scenario(scenario, seed=0)
        out = []
        for seed in range(2):
            w.reset(seed)
            out += list(np.hypot(*(w.goals - w.starts[:, :2]).T) - GOAL_TOLERANCE)
        return np.asarray(out)

    mod = load_script("path_lengths")
    np.testing.assert_allclose(mod.scenario_bounds("cross", 2), straight("cross"))  # no walls
    corridor = mod.scenario_bounds("corridor", 2)  # every robot must go through the 3 m corridor
    assert corridor.shape == (12,) and np.all(corridor >= straight("corridor") - 1e-9)
    assert np.all(np.isfinite(corridor)) and corridor.min() > 3.0


def test_narrow_length_variants_scale_only_x(tmp_path):
    import numpy as np

    mod = load_script("narrow_length")
    base, _ = same_episode(tmp_path, mod.narrow_yaml(1.0), "env_a_narrow")
    s065 = variant_world(tmp_path, mod.narrow_yaml(0.65), seed=3)
    np.testing.assert_allclose(s065.walls[:, [0, 2]], 0.65 * base.walls[:, [0, 2]])
    np.testing.assert_array_equal(s065.walls[:, [1, 3]], base.walls[:, [1, 3]])  # the width stays 1.8 m
    assert s065.n == base.n == 6 and len(s065.circles) + len(s065.polygons) == 3


def test_goal_turn_probe_places_each_goal_where_its_case_says_and_goal_seek_reaches_all():
    import numpy as np

    from lognav.sensing import goal_features
    from lognav.sim import World

    probe = load_script("goal_turn_probe")
    scenario, cases = probe.probe_scenario(heading=0.7)
    world = World(scenario, seed=0)
    g = goal_features(world.poses, world.goals)
    np.testing.assert_allclose(np.hypot(g[:, 0], g[:, 1]), [d for d, _ in cases], atol=1e-6)
    np.testing.assert_allclose(np.rad2deg(g[:, 2]), [b for _, b in cases], atol=1e-4)
    assert np.all(world.scans == world.max_range)  # 9 m apart: no robot sees another
    r = probe.run("goal-seek", sampled=False, episodes=1)
    assert r["arrive"] == 1.0 and r["orbit"] == 0.0


def test_encounter_probe_pairs_meet_at_the_crossing_and_goal_seek_collides_when_on_time():
    import numpy as np

    from lognav.sim import World

    probe = load_script("encounter_probe")
    scenario, cases = probe.encounter_scenario()
    world = World(scenario, seed=0)
    p, g = world.poses, world.goals
    for k, (angle, _side, shift) in enumerate(cases):
        a, b = 2 * k, 2 * k + 1
        crossing = (p[a, :2] + g[a]) / 2  # A's line: start 3 m before, goal 3 m past
        np.testing.assert_allclose(np.linalg.norm(crossing - p[b, :2]), probe.LEG + shift, atol=1e-9)
        hb = np.array([np.cos(p[b, 2]), np.sin(p[b, 2])])
        np.testing.assert_allclose(np.degrees(np.arccos(np.clip(hb[0], -1, 1))), angle, atol=1e-6)
        np.testing.assert_allclose(g[b], crossing + probe.LEG * hb, atol=1e-9)
    pair = np.arange(world.n) // 2  # starts and goals (paths run between them) out of other pairs' range
    ends = np.concatenate([p[:, :2], g])
    gaps = np.linalg.norm(ends[:, None] - ends[None], axis=2)
    other = np.tile(pair, 2)[:, None] != np.tile(pair, 2)[None]
    assert gaps[other].min() > world.max_range + 2 * world.radius
    r = probe.run("goal-seek", sampled=False, episodes=1)  # blind driving collides whenever both are on time
    assert r["by_angle"][180]["pair_collided"] == 1.0 and r["pair_collided"] > 0.5


def test_oncoming_probe_sees_b_ahead_and_blind_goal_seek_does_not_answer_it():
    import numpy as np

    from lognav.sensing import BEAM_ANGLES

    probe = load_script("oncoming_probe")
    world, index = probe.probe_world()
    ahead = int(np.abs(BEAM_ANGLES).argmin())
    seen = []

    def check(d):
        for site in probe.SITES:
            a, alone = index[(site, "with")], index[(site, "alone")]
            # A's forward beam ends on B's near side (the corridor's far opening is beyond the 6 m range)
            want = min(d[site] - world.radius, world.max_range)
            assert abs(world.scans[a, ahead] - want) < 0.02, (site, d[site])
            assert world.scans[alone, ahead] == world.max_range
        seen.append(d["open"])

    probe.drive(world, index, check)
    steps = np.diff(seen)
    np.testing.assert_allclose(steps, -2 * probe.SPEED * world.dt, atol=1e-6)  # head on at 1.2 m/s
    assert seen[-1] < 0.6
    r = probe.probe("goal-seek")  # ignores obstacles: the same command with B as alone
    for site in probe.SITES:
        assert r[site]["brake_distance"] is None and r[site]["mean_dw_1_3"] == 0.0
        assert all(v["dv"] == 0.0 and v["dw"] == 0.0 for v in r[site]["at"].values())


def test_readme_table_ii_is_what_the_committed_results_give():
    """README's Table II, its Aav table and its guard table are benchmarks/readme_table2.py's rendering of
    results/table2, table2-mean and table2-guard."""
    import json

    mod = load_script("readme_table2")
    sampled, mean, guard = (
        json.loads((ROOT / "results" / d / "table2.json").read_text())
        for d in ("table2", "table2-mean", "table2-guard")
    )
    readme = (ROOT / "README.md").read_text()
    table = mod.readme_table(sampled, mean)
    assert table.count("\n") == 1 + 5 * 5  # header, rule, 5 Env. x (4 methods + ORCA)
    best = [line for line in table.splitlines() if "**" in line.split("|")[3]]
    assert len(best) == 5  # one best learned Ar per Env.
    for rendered in (table, mod.aav_table(sampled), mod.guard_table(sampled, guard)):
        assert rendered in readme
