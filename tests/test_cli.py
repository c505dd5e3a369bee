"""The `lognav` command: scenario list, sim benchmark JSON, the demo's files, clear errors."""

import json
import subprocess
import sys

from lognav.cli import main
from lognav.scenarios.schema import available_scenarios


def test_scenarios_lists_every_shipped_file(capsys):
    assert main(["scenarios"]) == 0
    out = capsys.readouterr().out
    for name in available_scenarios():
        assert name in out
    assert "circle2" in out and " 20 " in out


def test_bench_sim_json(capsys):
    assert main(["bench", "sim", "--scenario", "cross", "--steps", "200", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["steps"] == 200 and r["steps_per_s"] > 0 and r["robots"] == 8


def test_demo_writes_gif_and_png(tmp_path, capsys):
    assert main(["demo", "--scenario", "real_static", "--out", str(tmp_path)]) == 0
    assert (tmp_path / "real_static_goal-seek.gif").stat().st_size > 1000
    assert (tmp_path / "real_static_goal-seek_trajectories.png").stat().st_size > 1000


def test_bad_scenario_gives_one_line_error_and_exit_2(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("time_limit: 10\nbounds: [0, 0, 5, 5]\n")
    r = subprocess.run(
        [sys.executable, "-m", "lognav.cli", "demo", "--scenario", str(p)], capture_output=True, text=True
    )
    assert r.returncode == 2 and "field 'robots'" in r.stderr and "Traceback" not in r.stderr
