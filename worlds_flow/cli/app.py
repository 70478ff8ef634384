"""The `worlds` command: the root Typer app and the `bench` group that stage modules add to."""

from __future__ import annotations

import typer

app = typer.Typer(
    name="worlds",
    help="WORLDS language-guided aerial search: maps, tours, sensing, missions, benchmarks.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
bench_app = typer.Typer(help="Benchmarks: each prints figures (medians, ratios to a baseline).",
                        no_args_is_help=True)
app.add_typer(bench_app, name="bench")
