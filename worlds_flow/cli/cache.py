"""`worlds cache info|prune`: what the prior/scene cache holds, and bounding it by hand (it is
bounded automatically on every write: least recently used first, ``$WORLDS_CACHE_MAX_MB``)."""

from __future__ import annotations

from typing import Annotated

import typer

from worlds_flow.cli.app import app

cache_app = typer.Typer(help="the on-disk cache of priors, scenes and renderer primitives")
app.add_typer(cache_app, name="cache")


@cache_app.command("info")
def info_cmd() -> None:
    """Folder, bound, and entries (most recently used first)."""
    from worlds_flow import paths
    from worlds_flow.sws.cache import entries, max_bytes

    es = entries()
    total = sum(size for _, size, _ in es)
    print(f"cache {paths.cache_dir()}: {len(es)} entries, {total / 1e6:.1f} MB "
          f"(bound {max_bytes() / 1e6:.0f} MB, $WORLDS_CACHE_MAX_MB)")
    for p, size, _ in es:
        print(f"  {p.name}  {size / 1e6:8.2f} MB")


@cache_app.command("prune")
def prune_cmd(
    max_mb: Annotated[
        float | None, typer.Option("--max-mb", help="keep at most this many MB (default: bound)")
    ] = None,
) -> None:
    """Remove least recently used entries until the cache fits (``--max-mb 0`` empties it)."""
    from worlds_flow.errors import ConfigError
    from worlds_flow.sws.cache import prune

    if max_mb is not None and not (0 <= max_mb < float("inf")):
        raise ConfigError(f"--max-mb {max_mb} is not a size", where="--max-mb",
                          fix="pass a number of megabytes >= 0")
    rep = prune(None if max_mb is None else int(max_mb * 1e6))
    print(f"removed {len(rep.removed)} entries ({rep.removed_bytes / 1e6:.1f} MB); kept "
          f"{rep.kept} ({rep.kept_bytes / 1e6:.1f} MB)")
