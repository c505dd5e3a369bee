"""ORCA imitation warm start: the demonstrations, the cloning loss, the trainer hook and its resume."""

import csv

import numpy as np
import pytest
import torch
from conftest import TINY_TRAIN

from lognav.policy import to_command
from lognav.sensing import from_codes
from lognav.train import ConfigError, Trainer
from lognav.train.config import validate_config
from lognav.train.imitation import collect_demonstrations, pretrain
from lognav.train.rollout import make_model

TINY = {
    **TINY_TRAIN,
    "name": "logmap-tinybc",
    "scenarios": [{"scenario": "cross", "worlds": 1}],
    "epochs": 1,
    "pretrain": {"samples": 300, "epochs": 2},
}


@pytest.mark.parametrize("method", ["logmap", "sensor"])
def test_demonstrations_are_orca_commands_of_robots_that_arrived(method):
    d = collect_demonstrations(method, 3, ["cross"], 300, seed=0, progress=False)
    m = d["act"].shape[0]
    assert m >= 300 and d["stats"]["samples"] == m
    assert d["goal"].shape == (m, 3) and d["ret"].shape == (m,)
    if method == "logmap":
        assert d["frames"].dtype == np.uint8 and d["frames"].shape == (m, 3, 48, 48)
        assert set(np.unique(from_codes(d["frames"]))) <= {0.0, 0.5, 1.0}
    else:
        assert d["frames"].dtype == np.float16 and d["frames"].shape == (m, 3, 960)
    assert np.all(np.abs(d["act"]) <= 1.0)
    cmd = to_command(d["act"])
    assert cmd[:, 0].max() > 0.3  # ORCA drives at speed most of the way
    # every kept robot arrived: its return ends with the arrival reward (+500 * 0.01 = 5)
    assert d["stats"]["arrived"] > 0 and np.isfinite(d["ret"]).all() and d["ret"].max() >= 5.0


def test_same_seed_same_demonstrations_and_bad_keep_is_an_error():
    a = collect_demonstrations("angular", 3, ["cross"], 200, seed=3, progress=False)
    b = collect_demonstrations("angular", 3, ["cross"], 200, seed=3, progress=False)
    assert np.array_equal(a["act"], b["act"]) and np.array_equal(a["frames"], b["frames"])
    with pytest.raises(ValueError, match="keep"):
        collect_demonstrations("angular", 3, ["cross"], 10, keep="some", progress=False)


def test_cloning_fits_the_demonstrations():
    torch.manual_seed(0)
    cfg = validate_config({**TINY, "method": "angular"})
    model = make_model(cfg.model_dump())
    d = collect_demonstrations("angular", 3, ["cross"], 400, seed=0, progress=False)
    rows = pretrain(model, d, epochs=8, minibatch_size=64, lr_policy=1e-3, progress=False)
    assert [r["epoch"] for r in rows] == list(range(1, 9))
    assert rows[-1]["bc_loss"] < 0.5 * rows[0]["bc_loss"]
    assert rows[-1]["v_loss"] < rows[0]["v_loss"]


def test_trainer_pretrains_once_and_resume_does_not_repeat_it(tmp_path):
    t = Trainer(validate_config(TINY), tmp_path)
    t.train(progress=False)
    rows = list(csv.DictReader(open(tmp_path / "pretrain.csv")))
    assert [int(r["epoch"]) for r in rows] == [1, 2]
    stats = torch.load(tmp_path / "latest.pt", weights_only=False)["pretrained"]
    assert stats["samples"] >= 300 and stats["passes"] == 2
    before = (tmp_path / "pretrain.csv").stat().st_mtime_ns
    r = Trainer.resume(tmp_path, epochs=2)
    assert r.pretrained == stats
    r.train(progress=False)
    assert (tmp_path / "pretrain.csv").stat().st_mtime_ns == before
    assert r.epoch == 2
    from lognav.ship import ship

    ship(tmp_path, tmp_path / "models", export=False)
    card = (tmp_path / "models" / "logmap-tinybc.md").read_text()
    assert "imitation warm start" in card and f"{stats['samples']:,} ORCA robot-steps" in card


def test_critic_warmup_epochs_leave_the_policy_as_cloned(tmp_path):
    cfg = validate_config({**TINY, "epochs": 2, "pretrain": {**TINY["pretrain"], "critic_epochs": 1}})
    t = Trainer(cfg, tmp_path)
    t.train(epochs=0, progress=False)  # the warm start alone
    cloned = [p.detach().clone() for p in t.model.policy_parameters()]
    value = [p.detach().clone() for p in t.model.value_parameters()]
    t.train(epochs=1, progress=False)
    assert all(torch.equal(a, b) for a, b in zip(cloned, t.model.policy_parameters(), strict=True))
    assert not all(torch.equal(a, b) for a, b in zip(value, t.model.value_parameters(), strict=True))
    t.train(epochs=2, progress=False)  # epoch 2: PPO moves the policy again
    assert not all(torch.equal(a, b) for a, b in zip(cloned, t.model.policy_parameters(), strict=True))
    from lognav.ship import ship

    ship(tmp_path, tmp_path / "models", export=False)
    assert "critic warm-up: PPO epochs 1-1" in (tmp_path / "models" / "logmap-tinybc.md").read_text()


def test_bad_pretrain_field_is_a_clear_config_error():
    with pytest.raises(ConfigError, match="pretrain.expert"):
        validate_config({**TINY, "pretrain": {"expert": "human"}})


def test_cloning_weight_falls_linearly_from_the_end_of_the_critic_warmup():
    cfg = validate_config(
        {**TINY, "epochs": 12, "pretrain": {**TINY["pretrain"], "critic_epochs": 2, "bc_coef": 0.5}}
    )
    w = [cfg.bc_weight(e) for e in range(12)]
    assert w[:2] == [0.0, 0.0]  # the policy is frozen then
    assert w[2] == 0.5 and w[7] == pytest.approx(0.25) and w[11] == pytest.approx(0.05)
    until = validate_config(
        {**TINY, "epochs": 12, "pretrain": {**TINY["pretrain"], "bc_coef": 1.0, "bc_until": 4}}
    )
    assert [until.bc_weight(e) for e in range(6)] == [1.0, 0.75, 0.5, 0.25, 0.0, 0.0]
    assert validate_config(TINY).bc_weight(0) == 0.0  # off by default
    with pytest.raises(ConfigError, match="pretrain.bc_coef"):
        validate_config({**TINY, "pretrain": {"bc_coef": -1}})


def test_cloning_term_pulls_the_policy_back_to_the_demonstrations(tmp_path):
    """The same PPO batch with and without the term: with a large weight the cloning loss falls."""
    from lognav.train.imitation import cloning_loss, demo_minibatch
    from lognav.train.ppo import ppo_update

    cfg = validate_config({**TINY, "method": "angular", "steps_per_epoch": 256, "minibatch_size": 64})
    d = collect_demonstrations("angular", 3, ["cross"], 400, seed=0, progress=False)
    rng = np.random.default_rng(0)
    n = 256
    batch = {
        "frames": torch.as_tensor(rng.uniform(0, 6, (n, 3, 48)), dtype=torch.float32),
        "goal": torch.as_tensor(rng.normal(size=(n, 3)), dtype=torch.float32),
        "act": torch.as_tensor(rng.normal(size=(n, 2)), dtype=torch.float32),
        "logp": torch.full((n,), -2.0),
        "adv": torch.as_tensor(rng.normal(size=n), dtype=torch.float32),
        "ret": torch.zeros(n),
    }
    every = demo_minibatch(d, np.arange(d["act"].shape[0]), "cpu")
    losses = {}
    for weight in (0.0, 10.0):
        torch.manual_seed(0)
        model = make_model(cfg.model_dump())
        pi_opt = torch.optim.Adam(model.policy_parameters(), lr=1e-3)
        v_opt = torch.optim.Adam(model.value_parameters(), lr=1e-3)
        for _ in range(5):
            stats = ppo_update(
                model, pi_opt, v_opt, batch, cfg, np.random.default_rng(1), demos=d, bc_weight=weight
            )
        with torch.no_grad():
            losses[weight] = cloning_loss(model, every["frames"], every["goal"], every["act"]).item()
        assert np.isnan(stats["bc_loss"]) == (weight == 0.0)
    assert losses[10.0] < 0.5 * losses[0.0]


def test_resumed_run_with_the_cloning_term_is_the_uninterrupted_run(tmp_path):
    """The demonstrations are not in latest.pt: a resumed run collects them again, the same (same seed)."""
    cfg = {**TINY, "epochs": 2, "pretrain": {**TINY["pretrain"], "bc_coef": 0.5}}
    whole = Trainer(validate_config(cfg), tmp_path / "whole")
    whole.train(progress=False)
    part = Trainer(validate_config(cfg), tmp_path / "part")
    part.train(epochs=1, progress=False)
    resumed = Trainer.resume(tmp_path / "part")
    assert resumed.demos is None
    resumed.train(progress=False)
    for a, b in zip(whole.model.state_dict().values(), resumed.model.state_dict().values(), strict=True):
        assert torch.equal(a, b)
    rows = list(csv.DictReader(open(tmp_path / "whole" / "log.csv")))
    assert all(float(r["bc_loss"]) > 0 for r in rows)
    from lognav.ship import ship

    ship(tmp_path / "whole", tmp_path / "models", export=False)
    card = (tmp_path / "models" / "logmap-tinybc.md").read_text()
    assert "cloning term in the PPO loss (`pretrain.bc_coef`): weight 0.5" in card
