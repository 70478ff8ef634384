"""Entry point of the `worlds` console script.

Every stage module registers its commands on the shared app (``worlds_flow.cli.app``); errors of the
`WorldsError` family are printed as what / where / fix, without a traceback, exit code 2.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys

from worlds_flow.errors import WorldsError

_COMMAND_MODULES = (
    "sws", "tour", "sensing", "agents", "flow", "evaluate", "report", "fly", "runmap",
)


def _load_commands():
    from worlds_flow.cli.app import app

    for name in _COMMAND_MODULES:
        mod = f"worlds_flow.cli.{name}"
        if importlib.util.find_spec(mod) is not None:
            importlib.import_module(mod)
    return app


def main(argv: list[str] | None = None) -> int:
    app = _load_commands()
    try:
        app(args=argv, standalone_mode=False)
    except WorldsError as e:
        print(f"error: {e.message}", file=sys.stderr)
        return e.exit_code
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except SystemExit as e:  # typer/click exits (e.g. --help) pass through
        return int(e.code or 0)
    except Exception as e:  # click usage errors come as click.exceptions.*
        import click

        if isinstance(e, click.exceptions.ClickException):
            e.show()
            return e.exit_code
        if isinstance(e, click.exceptions.Abort):
            return 1
        raise
    return 0


if __name__ == "__main__":
    sys.exit(main())
