"""map.png is drawn on request (`worlds map RUN_ID`), from the run's checkpointed final state."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.flow.support import Finished
from worlds_flow.cli import main
from worlds_flow.runfolder import RunFolder


def test_map_is_drawn_on_request(
    in_runs: Finished, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    run = RunFolder(in_runs.run_id, in_runs.runs)
    out = tmp_path / "m.png"
    assert main(["map", in_runs.run_id, "--out", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 10_000
    assert str(out.resolve()) in capsys.readouterr().out
    assert not run.map_path.exists()  # --out was honoured
    assert main(["map", "no-such-run"]) == 2
    assert "no run 'no-such-run'" in capsys.readouterr().err
