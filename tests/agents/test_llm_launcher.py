"""The package's one launcher of the local model server (`llm_server.launch_server`): a child
that cannot serve is reported with its own error and leaves no process behind. (Starting a real
server and stopping it by PID is exercised by tests/agents/test_llm_real_server.py.)"""

from __future__ import annotations

from pathlib import Path

import pytest

from worlds_flow.agents.llm_server import launch_server
from worlds_flow.errors import WorldsError


def test_a_server_that_cannot_start_is_an_error_with_its_reason(tmp_path: Path) -> None:
    missing = tmp_path / "nope.gguf"
    with pytest.raises(WorldsError) as e:
        launch_server(str(missing), ready_timeout_s=60)
    msg = e.value.message
    assert "exited with code 2" in msg and "no model file" in msg and str(missing) in msg
    assert "worlds model serve" in e.value.fix
