"""`lognav ship`: a run directory becomes models/<name>.{pt,onnx,csv,png,md} with a model card."""

import json

import numpy as np
import pytest
import torch
from test_train import TINY as TRAIN_TINY

from lognav.cli import main
from lognav.machine import describe, machine_info
from lognav.policy import load_policy
from lognav.ship import ShipError, ship
from lognav.train import Trainer
from lognav.train.config import validate_config

# the trainer tests' tiny run, named like a shipped model so that its card gets Table II rows
TINY = {**TRAIN_TINY, "name": "logmap-comb1", "scenarios": [{"scenario": "cross", "worlds": 1}], "seed": 3}


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("run")
    Trainer(validate_config(TINY), d).train(progress=False)
    return d


def test_ship_writes_every_file_and_a_card_with_the_evaluation(run_dir, tmp_path):
    table = tmp_path / "table2.json"
    row = {
        "env": "Env. c",
        "scenario": "circle2",
        "method": "logarithmic map",
        "Ar": 0.5,
        "Aav": 0.4,
        "Atd": 11.0,
        "paper_Ar": 0.808,
        "paper_Aav": 0.483,
        "paper_Atd": 10.9,
        "collision_static": 0.1,
        "collision_robot": 0.2,
        "timeout": 0.2,
        "n_robot_episodes": 20,
        "note": "",
    }
    other = dict(row, method="map-based", Ar=0.9)
    table.write_text(json.dumps({"rows": [row, other]}))
    r = ship(run_dir, tmp_path / "models", table)
    names = sorted(p.split("/")[-1] for p in r["files"])
    want = [f"logmap-comb1.{e}" for e in ("csv", "md", "onnx", "png", "pt")]
    assert names == want
    card = (tmp_path / "models" / "logmap-comb1.md").read_text()
    assert "seed 3" in card and "trained 2 epochs = 128 samples" in card
    assert "| Env. c | circle2 | logarithmic map | 0.500 |" in card
    assert "map-based" not in card  # only this model's rows (and ORCA's)
    assert "bit for bit on the CPU type that trained it; on another CPU a retrain is a fresh draw" in card
    assert f"- trained on: {describe(machine_info())} from epoch 0" in card  # the run's own record
    rec = torch.load(tmp_path / "models" / "logmap-comb1.pt", weights_only=True)
    assert "optimizers" not in rec and rec["shipped"]["epochs_trained"] == 2 and rec["parts"] == "actor"
    assert rec["shipped"]["trained_on"][0]["cpu"] == machine_info()["cpu"]
    assert not any(k.startswith("critic.") for k in rec["model"])
    best = torch.load(run_dir / "best.pt", weights_only=True)
    for k in ("method", "frame_shape", "n_frames", "channels"):
        assert rec[k] == best[k] and not isinstance(rec[k], tuple)  # as trained, lists as saved
    assert rec["frame_stride"] == best.get("frame_stride", 1)


def test_shipped_checkpoint_acts_like_the_runs_best(run_dir, tmp_path):
    ship(run_dir, tmp_path, export=False)
    a, b = load_policy(run_dir / "best.pt"), load_policy(tmp_path / "logmap-comb1.pt")
    rng = np.random.default_rng(0)
    obs = {"frames": rng.random((5, 3, 48, 48), np.float32), "goal": rng.random((5, 3), np.float32)}
    np.testing.assert_array_equal(a.act(obs), b.act(obs))
    with pytest.raises(RuntimeError, match="no value network"):
        b.model.value(torch.as_tensor(obs["frames"]), torch.as_tensor(obs["goal"]))


def test_a_log_map_variant_ships_as_the_log_map_row_and_a_variant_name_is_refused(tmp_path):
    # the file name's method is the Table II row; the checkpoint's method is the encoder behind it
    cfg = {**TINY, "method": "logmappaper", "epochs": 1}
    run = tmp_path / "run"
    Trainer(validate_config(cfg), run).train(progress=False)
    ship(run, tmp_path / "models", export=False)
    card = (tmp_path / "models" / "logmap-comb1.md").read_text()
    assert card.startswith("# logmap-comb1: logarithmic map policy trained on Comb1")
    assert "- method `logmappaper` (serving Table II row `logmap`)" in card
    assert load_policy(tmp_path / "models" / "logmap-comb1.pt").method == "logmappaper"
    other = tmp_path / "run2"
    Trainer(validate_config({**cfg, "name": "logmappaper-comb1"}), other).train(progress=False)
    with pytest.raises(ShipError, match="names no Table II method .*encoder is 'logmappaper'"):
        ship(other, tmp_path / "m2", export=False)
    assert not (tmp_path / "m2").exists()
    # a trial's own name with a row's encoder ships under that row, as before
    third = tmp_path / "run3"
    Trainer(validate_config({**TINY, "epochs": 1, "name": "crowd12-comb1"}), third).train(progress=False)
    ship(third, tmp_path / "m3", export=False)
    card3 = (tmp_path / "m3" / "crowd12-comb1.md").read_text()
    assert card3.startswith("# crowd12-comb1: logarithmic map policy")


def test_ship_names_a_directory_that_is_not_a_run(tmp_path, capsys):
    with pytest.raises(ShipError, match="no best.pt"):
        ship(tmp_path, tmp_path / "models")
    assert main(["ship", str(tmp_path), "--models", str(tmp_path / "m")]) == 2
    assert "no best.pt" in capsys.readouterr().err


def test_card_names_a_frame_stride_only_when_it_is_not_the_papers():
    from lognav.ship import stride_note

    assert stride_note(1) == ""
    assert stride_note(3) == " (3 steps = 0.3 s apart)"


def test_card_names_a_stacked_goal_only_when_there_is_one():
    from lognav.ship import goal_note

    assert goal_note(1) == ""
    assert goal_note(3) == ", goal vector stacked over 3 steps"


def test_card_names_a_mean_squash_only_when_there_is_one():
    from lognav.ship import squash_note

    assert squash_note("none") == ""
    assert "tanh" in squash_note("tanh")


def test_cards_rewrites_only_the_evaluation_section_with_each_table(tmp_path, capsys):
    base = {
        "env": "Env. e",
        "scenario": "corridor",
        "method": "logarithmic map",
        "Aav": 0.2,
        "Atd": 7.0,
        "paper_Ar": 0.86,
        "paper_Aav": 0.628,
        "paper_Atd": 6.38,
        "collision_static": 0.0,
        "collision_robot": 0.0,
        "timeout": 0.5,
        "n_robot_episodes": 300,
        "note": "",
    }
    mean, sampled = tmp_path / "mean.json", tmp_path / "sampled.json"
    mean.write_text(json.dumps({"episodes": 50, "rows": [dict(base, Ar=0.42)]}))
    sampled.write_text(json.dumps({"episodes": 50, "actions": "sampled", "rows": [dict(base, Ar=0.68)]}))
    guarded = tmp_path / "guard.json"
    row = dict(base, Ar=0.72, method="logarithmic map + guard")
    guarded.write_text(json.dumps({"episodes": 50, "actions": "sampled", "guard": True, "rows": [row]}))
    card = tmp_path / "logmap-comb1.md"
    head, tail = "# logmap-comb1\n\nnotes stay\n\n", "\n## Config\n\n```yaml\nseed: 0\n```\n"
    card.write_text(head + "## Evaluation on the test scenarios\n\nold rows\n" + tail)
    tables = ["--table", str(sampled), "--table", str(mean), "--table", str(guarded)]
    assert main(["cards", str(card), *tables]) == 0
    text = card.read_text()
    assert text.startswith(head) and text.endswith(tail) and "old rows" not in text
    i, j, k = text.index("| 0.680 |"), text.index("| 0.420 |"), text.index("| 0.720 |")
    assert i < j < k and "--sampled`: actions sampled" in text[:i] and "the mean action" in text[i:j]
    assert "behind the safety guard" in text[j:k] and "behind the safety guard" not in text[:j]
    bad = tmp_path / "notamodel.md"
    bad.write_text("x")
    assert main(["cards", str(bad), "--table", str(mean)]) != 0
    assert "notamodel.md" in capsys.readouterr().err
    assert main(["cards", str(card), "--table", str(tmp_path / "absent.json")]) != 0
    assert "absent.json: not a readable" in capsys.readouterr().err and card.read_text() == text


SHIPPED_RETRAINS = {
    # shipped model -> the committed trial run it retrained bit for bit (session 47's check)
    "logmap-comb1": "session44-paperwarp/paper_s0",
    "logmap-comb2": "session45-comb2-probe/paper_s0",
}


@pytest.mark.parametrize("name", sorted(SHIPPED_RETRAINS))
def test_shipped_log_map_is_the_committed_trial_run_bit_for_bit(name):
    """The cards say the shipped log maps retrain bit for bit (on their CPU type): their training logs equal
    the trial runs committed under benchmarks/results/ in every column but the timings, and the cards name
    the encoder and the config they were trained from."""
    from pathlib import Path

    from lognav.ship import read_log

    root = Path(__file__).resolve().parents[1]
    shipped = read_log(root / "models" / f"{name}.csv")
    trial = read_log(root / "benchmarks" / "results" / SHIPPED_RETRAINS[name] / "log.csv")
    cols = list(shipped[0])[: list(shipped[0]).index("log_std_w") + 1]
    assert len(shipped) == len(trial) == 250
    assert [[r[c] for c in cols] for r in shipped] == [[r[c] for c in cols] for r in trial]
    card = (root / "models" / f"{name}.md").read_text()
    assert "method `logmappaper` (serving Table II row `logmap`)" in card
    assert f"retrain: `lognav train --config configs/{name}.yaml`" in card
    assert "method: logmappaper" in (root / "configs" / f"{name}.yaml").read_text()
