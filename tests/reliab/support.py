"""Driving the `worlds` console script the way a user does (a subprocess), and reading what it
says: exit code, a what/where/fix message, never a traceback."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

from worlds_flow.paths import REPO_ROOT

MISSIONS = REPO_ROOT / "configs" / "missions"
FAST = MISSIONS / "helsinki_station_parking.yaml"  # demo map, 1 stop: the quickest mission
OTHER = MISSIONS / "helsinki_cathedral_east.yaml"  # another mission on the same map


def console_script() -> str:
    """The installed `worlds` entry point of this interpreter's environment."""
    exe = Path(sys.executable).parent / "worlds"
    return str(exe) if exe.is_file() else (shutil.which("worlds") or "worlds")


@dataclass
class Ran:
    args: list[str]
    rc: int
    out: str
    err: str

    @property
    def text(self) -> str:
        return self.out + self.err

    def __str__(self) -> str:  # shown by pytest on a failed assert
        return f"worlds {' '.join(self.args)} -> {self.rc}\n{self.out[-1500:]}\n{self.err[-2500:]}"


def worlds(
    *args: str | Path,
    env: dict[str, str] | None = None,
    cwd: Path | None = None,
    timeout: float = 180.0,
    prefix: list[str] | None = None,
) -> Ran:
    argv = [str(a) for a in args]
    p = subprocess.run(
        [*(prefix or []), console_script(), *argv],
        env={**os.environ, **(env or {})},
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    return Ran(argv, p.returncode, p.stdout, p.stderr)


def assert_clear_error(r: Ran, *needles: str, rc: int = 2) -> None:
    """Exit ``rc`` (2), no traceback, an ``error:`` line (or click's usage block), and every
    ``needle`` (case-insensitive) in the output."""
    assert r.rc == rc, str(r)
    assert "Traceback" not in r.text, str(r)
    low = r.text.lower()
    assert "error" in low, str(r)
    for n in needles:
        assert n.lower() in low, f"{n!r} not in:\n{r}"


def assert_what_where_fix(r: Ran, *needles: str) -> None:
    """A WorldsError message: ``error: <where>: <what>`` and a ``fix:`` line."""
    assert_clear_error(r, *needles)
    assert "error: " in r.err and "fix: " in r.err, str(r)
