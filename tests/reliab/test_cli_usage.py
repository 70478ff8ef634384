"""Usage errors of the console script (issue 12 item 3): click's own exceptions -- from the click
Typer bundles or a separate click, whichever the pinned range installs -- are usage messages with
exit code 2, never a traceback. Before the fix `worlds`, `worlds run`, an unknown option and a
non-integer `--limit` all ended in a traceback with exit code 1."""

from __future__ import annotations

import pytest

from tests.reliab.support import assert_clear_error, worlds

CASES = [
    ((), ("usage",)),  # no command: the help, exit 2
    (("run",), ("missing argument",)),
    (("run", "x.yaml", "--bogus"), ("no such option", "--bogus")),
    (("sws", "find", "demo", "--limit", "abc"), ("--limit",)),
    (("tour", "plan", "--time-limit", "soon"), ("--time-limit",)),
    (("nosuchcommand",), ("nosuchcommand",)),
    (("runs", "prune", "--keep", "many"), ("--keep",)),
    (("resume",), ("missing argument",)),
    (("fork", "r1"), ("--checkpoint",)),
]


@pytest.mark.parametrize(("args", "needles"), CASES,
                         ids=[" ".join(a) or "(none)" for a, _ in CASES])
def test_usage_errors_exit_2_without_traceback(args: tuple[str, ...], needles: tuple[str, ...]):
    r = worlds(*args)
    assert_clear_error(r, *needles)


def test_help_still_exits_0() -> None:
    r = worlds("--help")
    assert r.rc == 0 and "Traceback" not in r.text and "run" in r.out
