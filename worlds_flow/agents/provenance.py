"""What a fork changed about the agents: prompt hashes and model names, old -> new, so a branch
records exactly which prompt or model differs from its source (``forked_from.changed``)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from worlds_flow.agents.base import AgentsConfig
from worlds_flow.errors import ConfigError


def prompt_hashes_of(cfg: AgentsConfig) -> dict[str, str]:
    """name -> "v<version>:<sha256[:16]>" of the prompts this config uses (overrides applied)."""
    from worlds_flow.prompts import load_prompts

    return {n: f"v{p.version}:{p.sha256[:16]}"
            for n, p in load_prompts(cfg.prompts_dir, cfg.prompts).items()}


def agents_changes(old: AgentsConfig, new: AgentsConfig) -> dict[str, Any]:
    """{"prompts": {name: [old, new]}, "models": {field: [old, new]}} for what differs."""
    a, b = prompt_hashes_of(old), prompt_hashes_of(new)
    prompts = {n: [a.get(n), b.get(n)] for n in sorted(set(a) | set(b)) if a.get(n) != b.get(n)}
    models = {f: [getattr(old, f), getattr(new, f)]
              for f in ("backend", "model", "examiner_model", "judge_model", "base_url",
                        "tool_mode") if getattr(old, f) != getattr(new, f)}
    return {"prompts": prompts, "models": models}


def prompt_overrides(items: list[str] | None) -> list[str]:
    """``["examiner=path.md"]`` -> ``["agents.prompts.examiner=/abs/path.md"]`` (--set form)."""
    from worlds_flow.prompts import PROMPT_NAMES

    out = []
    for item in items or []:
        name, sep, path = item.partition("=")
        name = name.strip()
        if not sep or not name or not path.strip():
            raise ConfigError(f"--prompt {item!r} is not NAME=FILE", where="--prompt",
                              fix="write e.g. --prompt examiner=my_examiner.md")
        if name not in PROMPT_NAMES:
            raise ConfigError(f"no prompt named {name!r}", where="--prompt",
                              fix=f"prompts are: {', '.join(PROMPT_NAMES)}")
        p = Path(path.strip()).expanduser()
        if not p.is_file():
            raise ConfigError(f"prompt file {str(p)!r} not found", where="--prompt",
                              fix="copy prompts/NAME.md, edit it, and pass its path")
        out.append(f"agents.prompts.{name}={p.resolve()}")
    return out


__all__ = ["agents_changes", "prompt_hashes_of", "prompt_overrides"]
