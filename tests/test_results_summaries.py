"""Every committed results table regenerates from the committed run data.

A session's `benchmarks/results/<session>/summarize.py` prints its `summary.md` from the run files committed
beside it (and from earlier sessions' folders). This checks that the printout equals the committed file byte
for byte, so a table in the docs can be rebuilt from a clean clone and no run it cites lives only on the
machine that ran it.
"""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"
LIVE = {
    "session16-sampled": "reads results/table2/, which every re-ship since session 16 has re-made",
}
"""Sessions whose summarize.py reads outputs that later sessions overwrite, with why."""

SUMMARIZED = sorted(
    p.parent.name for p in RESULTS.glob("*/summarize.py") if (p.parent / "summary.md").exists()
)


def test_the_live_exceptions_are_still_summarized_sessions():
    assert set(LIVE) <= set(SUMMARIZED)
    assert len(SUMMARIZED) - len(LIVE) >= 10


@pytest.mark.parametrize("session", [s for s in SUMMARIZED if s not in LIVE])
def test_summary_regenerates_byte_for_byte(session):
    folder = RESULTS / session
    out = subprocess.run(
        [sys.executable, str(folder / "summarize.py")], cwd=ROOT, capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout == (folder / "summary.md").read_text(), (
        f"{session}/summary.md is not what summarize.py prints"
    )
