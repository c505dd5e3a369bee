"""std_mode "state" (session 37 trial): a per-state log-std that starts as the shipped parameter exactly."""

import csv

import numpy as np
import pytest
import torch
import yaml
from conftest import TINY_TRAIN as TINY

from lognav.deploy import DeployError, export_onnx
from lognav.policy import ActorCritic, load_policy
from lognav.policy.checkpoint import Policy, build_model, model_record
from lognav.policy.networks import LOG_STD_BOUNDS
from lognav.train import Trainer
from lognav.train.config import validate_config
from lognav.train.ppo import ppo_losses


def pair(method="logmap", shape=(48, 48), channels=(8, 16, 32)):
    """The same seed in both modes: (parameter model, state model)."""
    torch.manual_seed(3)
    plain = ActorCritic(method, shape, 3, channels)
    torch.manual_seed(3)
    state = ActorCritic(method, shape, 3, channels, std_mode="state")
    return plain, state


@pytest.mark.parametrize(("method", "shape"), [("logmap", (48, 48)), ("sensor", (960,))])
def test_state_mode_starts_as_the_parameter_distribution_exactly(method, shape):
    plain, state = pair(method, shape)
    for k, v in plain.state_dict().items():  # every shared weight drew the same initial value
        assert torch.equal(v, state.state_dict()[k]), k
    frames, goal = torch.rand(5, 3, *shape), torch.randn(5, 3)
    with torch.no_grad():
        a, b = plain.dist(frames, goal), state.dist(frames, goal)
    assert torch.equal(a.mean, b.mean) and torch.equal(a.stddev, b.stddev)
    assert state.log_std_head.weight.shape == (2, state.actor.head.in_features)


def test_state_log_std_varies_with_the_state_is_clamped_and_does_not_train_the_trunk():
    _, m = pair()
    torch.manual_seed(0)
    frames, goal = torch.rand(8, 3, 48, 48), torch.randn(8, 3)
    torch.nn.init.normal_(m.log_std_head.weight, 0.0, 0.05)
    _, log_std = m.mean_log_std(frames, goal)
    assert log_std.shape == (8, 2) and log_std.dtype == torch.float32
    assert log_std[:, 0].std() > 1e-4  # differs between states
    log_std.sum().backward()
    assert all(p.grad is None for p in m.actor.parameters())  # read detached: the trunk sees no std gradient
    assert m.log_std_head.weight.grad is not None and m.log_std.grad is not None
    torch.nn.init.constant_(m.log_std_head.weight, 10.0)
    with torch.no_grad():
        low, high = m.mean_log_std(frames, -goal)[1].min(), m.mean_log_std(frames, goal)[1].max()
    assert LOG_STD_BOUNDS[0] <= low and high <= LOG_STD_BOUNDS[1]
    assert any(m.log_std_head.weight is p for p in m.policy_parameters())
    with pytest.raises(ValueError, match="std_mode"):
        ActorCritic("logmap", (48, 48), std_mode="network")


def test_ppo_loss_uses_the_per_state_std():
    _, m = pair()
    torch.manual_seed(1)
    frames, goal, act = torch.rand(6, 3, 48, 48), torch.randn(6, 3), torch.randn(6, 2)
    with torch.no_grad():
        torch.nn.init.normal_(m.log_std_head.weight, 0.0, 0.05)
        d = m.dist(frames, goal)
        old = d.log_prob(act).sum(-1)
    *_, ratio, _ = ppo_losses(m, frames, goal, act, old, torch.ones(6), torch.zeros(6), 0.2)
    torch.testing.assert_close(ratio, torch.ones(6))  # the same per-state distribution the rollout sampled
    with torch.no_grad():
        flat = torch.distributions.Normal(d.mean, m.log_std.exp().expand_as(d.mean)).log_prob(act).sum(-1)
    assert not torch.allclose(old, flat)


def test_sampled_policy_draws_with_each_state_own_std_and_the_mode_travels_in_the_checkpoint(tmp_path):
    _, m = pair()
    with torch.no_grad():
        m.log_std_head.weight.zero_()
    rec = model_record(m)
    assert rec["std_mode"] == "state"
    loaded = build_model(rec)
    assert loaded.std_mode == "state" and loaded.log_std_head is not None
    old = {k: v for k, v in model_record(pair()[0]).items() if k != "std_mode"}  # before session 37
    assert build_model(old).std_mode == "parameter"
    # two states (one scan, two goals), two spreads
    torch.manual_seed(2)
    frames = torch.rand(1, 3, 48, 48).repeat(400, 1, 1, 1)
    goal = torch.zeros(400, 3)
    goal[200:, 0] = 5.0
    with torch.no_grad():
        _, ls = loaded.mean_log_std(frames, goal)
    assert torch.equal(ls[0], ls[199])
    with torch.no_grad():
        h = loaded.actor.features(frames[[0, 200]], goal[[0, 200]])
        w = torch.zeros_like(loaded.log_std_head.weight)
        j = int((h[1] - h[0]).abs().argmax())
        w[:, j] = -1.5 / float(h[1, j] - h[0, j])  # log-std 1.5 lower in the second state
        loaded.log_std_head.weight.copy_(w)
    pol = Policy(loaded)
    obs = {"frames": frames.numpy(), "goal": goal.numpy()}
    cmd, mean_cmd = pol.act(obs, deterministic=False, rng=np.random.default_rng(0)), pol.act(obs)
    spread = [np.abs(cmd[s, 1] - mean_cmd[s, 1]).mean() for s in (slice(0, 200), slice(200, 400))]
    assert spread[0] > 2.5 * spread[1]  # std 0.61 against 0.14
    with pytest.raises(DeployError, match="std_mode 'state'"):
        export_onnx(loaded, tmp_path / "p.onnx")


def test_state_mode_trains_logs_its_mean_log_std_and_resumes(tmp_path):
    cfg = validate_config({"name": "tiny", **TINY, "std_mode": "state"})
    t = Trainer(cfg, tmp_path)
    t.train(progress=False)
    assert t.model.std_mode == "state" and t.model.log_std_head.weight.abs().sum() > 0
    rows = list(csv.DictReader(open(tmp_path / "log.csv")))
    assert all(LOG_STD_BOUNDS[0] < float(r["log_std_v"]) < LOG_STD_BOUNDS[1] for r in rows)
    assert float(rows[-1]["log_std_v"]) != t.model.log_std[0].item()  # the state mean, not the parameter
    assert yaml.safe_load((tmp_path / "config.yaml").read_text())["std_mode"] == "state"
    assert load_policy(tmp_path / "best.pt").model.std_mode == "state"
    r = Trainer.resume(tmp_path, epochs=3)
    r.train(progress=False)
    assert r.epoch == 3 and r.model.std_mode == "state"
    assert validate_config({"name": "tiny", **TINY}).std_mode == "parameter"  # every shipped model
