"""`worlds bench check-missions`: verify a hand-written episode set's stated map facts."""

from __future__ import annotations

from typing import Annotated

import typer

from worlds_flow.cli.app import bench_app
from worlds_flow.errors import ConfigError


@bench_app.command("check-missions")
def bench_check_missions(
    episodes: Annotated[str, typer.Argument(help="episode set (configs/bench/episodes/*.json)")],
) -> None:
    """Every mission's facts (meta.facts) hold for its target and for no look-alike; start pose
    150-500 m away at 50 m AGL; a recorded target_xy is the target's scoring point. Exit code 2
    when a mission fails."""
    from worlds_flow.eval.episodes import load_episode_set
    from worlds_flow.eval.mission_check import check_episode_set

    es = load_episode_set(episodes)
    results = check_episode_set(es.episodes)
    bad = [r for r in results if not r.ok]
    for r in results:
        typer.echo(f"{'ok ' if r.ok else 'BAD'} {r.episode_id}"
                   + ("" if r.ok else f": {'; '.join(r.problems)}"))
    typer.echo(f"{len(results) - len(bad)}/{len(results)} missions verified")
    if bad:
        raise ConfigError(f"{len(bad)} mission(s) fail their checks", where=episodes,
                          fix="correct what each BAD line names (meta.facts, target_xy, the "
                          "start) in those missions")
