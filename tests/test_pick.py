"""`lognav pick`: the best of several seeds of one recipe by the in-training test (session 38's rule)."""

import csv

import pytest
import yaml
from test_ship import TINY

from lognav.cli import main
from lognav.ship import ShipError, pick_run, score_run
from lognav.train.config import save_config, validate_config


def fake_run(root, name: str, seed: int, tests: dict[int, float], **config) -> str:
    """A run directory with the config of `TINY` (`seed`, `config` on top) and a log.csv whose tested
    epochs have the test reach `tests` ({epoch: reach}; every other epoch untested, as the trainer logs)."""
    d = root / name
    d.mkdir()
    save_config(validate_config({**TINY, "seed": seed, **config}), d / "config.yaml")
    with open(d / "log.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["epoch", "ReachRate"])
        for epoch in range(1, max(tests) + 1):
            w.writerow([epoch, tests.get(epoch, "nan")])
    return str(d)


def test_the_pick_is_the_highest_best_reach_then_the_late_mean_then_the_lower_seed(tmp_path):
    low = fake_run(tmp_path, "low", 0, {20: 0.5, 120: 0.8, 140: 0.6})
    high = fake_run(tmp_path, "high", 1, {20: 0.9, 120: 0.7, 140: 0.9})
    chosen, scores = pick_run([low, high])
    assert chosen.run.name == "high" and chosen.seed == 1
    assert (scores[1].best_reach, scores[1].best_epoch) == (0.9, 140)  # ties to the later epoch, as best.pt
    assert scores[1].late_reach == pytest.approx(0.8)  # epochs 120 and 140 only
    # the same best reach: the higher mean from epoch 100 on wins, whatever the order or the seeds
    steady = fake_run(tmp_path, "steady", 2, {20: 0.5, 120: 0.9, 140: 0.85})
    assert pick_run([high, steady])[0].run.name == "steady"
    assert pick_run([steady, high])[0].run.name == "steady"
    # equal in both: the lower seed
    twin = fake_run(tmp_path, "twin", 0, {20: 0.5, 120: 0.9, 140: 0.85})
    assert pick_run([steady, twin])[0].seed == 0


def test_a_short_run_averages_every_test_when_none_is_late(tmp_path):
    run = fake_run(tmp_path, "short", 0, {2: 0.2, 4: 0.6})
    assert score_run(run).late_reach == pytest.approx(0.4)


def test_the_pick_refuses_what_is_not_draws_of_one_recipe(tmp_path):
    a = fake_run(tmp_path, "a", 0, {20: 0.5})
    b = fake_run(tmp_path, "b", 1, {20: 0.6}, lr_policy=1e-4)
    with pytest.raises(ShipError, match="config fields differ: lr_policy"):
        pick_run([a, b])
    untested = fake_run(tmp_path, "untested", 2, {3: float("nan")})
    with pytest.raises(ShipError, match="no tested epoch"):
        pick_run([a, untested])
    with pytest.raises(ShipError, match="no log.csv"):
        pick_run([a, str(tmp_path / "missing")])
    with pytest.raises(ShipError, match="no run directories"):
        pick_run([])


def test_a_config_written_before_a_field_existed_reads_as_its_default(tmp_path):
    new = fake_run(tmp_path, "new", 0, {20: 0.5})
    old = fake_run(tmp_path, "old", 1, {20: 0.6})
    cfg = yaml.safe_load(open(f"{old}/config.yaml"))
    del cfg["std_mode"]  # session 37's field, absent from earlier runs' config.yaml
    yaml.safe_dump(cfg, open(f"{old}/config.yaml", "w"))
    assert pick_run([new, old])[0].run.name == "old"


def test_cli_prints_the_ranking_or_only_the_picks_path(tmp_path, capsys):
    a = fake_run(tmp_path, "a", 0, {20: 0.5})
    b = fake_run(tmp_path, "b", 1, {20: 0.6})
    assert main(["pick", a, b]) == 0
    out = capsys.readouterr().out
    assert f"| {b} | 1 | 0.600 (20) | 0.600 | **pick** |" in out and f"pick: {b}" in out
    assert main(["pick", "--path-only", a, b]) == 0
    assert capsys.readouterr().out == f"{b}\n"
    assert main(["pick", a, str(tmp_path / "missing")]) == 2
    assert "no log.csv" in capsys.readouterr().err


def test_configs_compare_without_resolving_scenario_paths_and_a_bad_one_is_named(tmp_path):
    runs = [fake_run(tmp_path, f"r{seed}", seed, {20: 0.5 + seed / 10}) for seed in (0, 1)]
    for run in runs:  # a trial scenario given relative to a checkout that is not the working directory
        cfg = yaml.safe_load(open(f"{run}/config.yaml"))
        cfg["scenarios"] = [{"scenario": "elsewhere/trial_crowd.yaml", "worlds": 2}]
        yaml.safe_dump(cfg, open(f"{run}/config.yaml", "w"))
    assert pick_run(runs)[0].seed == 1
    cfg["method"] = "no-such-method"
    yaml.safe_dump(cfg, open(f"{runs[1]}/config.yaml", "w"))
    with pytest.raises(ShipError, match="r1/config.yaml: not a lognav training config"):
        pick_run(runs)
