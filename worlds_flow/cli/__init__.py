"""Entry point of the `worlds` console script.

Every stage module registers its commands on the shared app (``worlds_flow.cli.app``); errors of the
`WorldsError` family are printed as what / where / fix, without a traceback, exit code 2.
"""

from __future__ import annotations

import contextlib
import importlib
import importlib.util
import sys

from worlds_flow.errors import WorldsError

_COMMAND_MODULES = (
    "sws", "tour", "sensing", "agents", "flow", "runs", "evaluate", "report", "fly", "runmap",
    "model", "iterate", "missions", "cache",
)


def _load_commands():
    from worlds_flow.cli.app import app

    for name in _COMMAND_MODULES:
        mod = f"worlds_flow.cli.{name}"
        if importlib.util.find_spec(mod) is not None:
            importlib.import_module(mod)
    return app


def main(argv: list[str] | None = None) -> int:
    """Run the app in click's standalone mode: click (bundled in Typer or not, any version the
    dependency range allows) prints its own usage errors -- missing argument, unknown option, a
    value of the wrong type -- as usage text with exit code 2, no traceback. Our error family,
    storage faults and interrupts are handled here."""
    app = _load_commands()
    args = list(sys.argv[1:] if argv is None else argv)
    if not args:  # the command list, then what is wrong and how to go on
        with contextlib.suppress(SystemExit):
            app(args=["--help"], standalone_mode=True, prog_name="worlds")
        print("error: no command given\nfix: pick one of the commands above, e.g. "
              "worlds run configs/missions/helsinki_yellow_suv.yaml", file=sys.stderr)
        return 2
    try:
        app(args=args, standalone_mode=True, prog_name="worlds")
    except WorldsError as e:
        print(f"error: {e.message}", file=sys.stderr)
        return e.exit_code
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except SystemExit as e:  # click's standalone exits: 0 done, 2 usage error, 1 abort
        code = e.code
        return code if isinstance(code, int) else (0 if code is None else 1)
    except OSError as e:  # a disk / permission fault none of the commands anticipated
        fault = _os_error(e)
        print(f"error: {fault.message}", file=sys.stderr)
        return fault.exit_code
    return 0


def _os_error(e: OSError) -> WorldsError:
    import errno

    from worlds_flow.errors import StorageError

    where = e.filename if e.filename is not None else "(file system)"
    if e.errno == errno.ENOSPC:
        fix = "free disk space or point $WORLDS_RUNS at another disk; resume the run afterwards"
    elif e.errno in (errno.EACCES, errno.EPERM, errno.EROFS):
        fix = "make that folder writable or point $WORLDS_RUNS elsewhere"
    else:
        fix = "check the path, its permissions and the free space"
    return StorageError(e.strerror or str(e), where=str(where), fix=fix)


if __name__ == "__main__":
    sys.exit(main())
