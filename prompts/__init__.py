"""Role prompts as versioned templates (reasoner_interpret, reasoner_ground, reasoner_ask,
reasoner_update, examiner, judge, judge_tight).

Each prompt is a Markdown file with a small front matter (``name``, ``version``, ``role``) and a
body with ``$placeholders`` (`string.Template`, so JSON braces in the body need no escaping). The
sha256 of the file goes into checkpoint metadata, so a run records exactly which text it used.
"""

from __future__ import annotations

import hashlib
import string
from dataclasses import dataclass
from pathlib import Path

from worlds_flow.errors import AgentError, ConfigError

PROMPTS_DIR = Path(__file__).parent
PROMPT_NAMES: tuple[str, ...] = (
    "reasoner_interpret", "reasoner_ground", "reasoner_ask", "reasoner_update", "examiner",
    "judge", "judge_tight",
)


@dataclass(frozen=True)
class Prompt:
    name: str
    version: str
    role: str
    text: str  # the body, with $placeholders
    sha256: str  # of the whole file
    path: str

    @property
    def placeholders(self) -> set[str]:
        return {m.group("named") or m.group("braced")
                for m in string.Template.pattern.finditer(self.text)
                if m.group("named") or m.group("braced")}

    def render(self, **values: object) -> str:
        """Fill every placeholder; a missing one is an AgentError naming it."""
        missing = self.placeholders - set(values)
        if missing:
            raise AgentError(f"prompt {self.name!r} needs {', '.join(sorted(missing))}",
                             where=self.path, fix="pass every placeholder to render()")
        return string.Template(self.text).substitute({k: str(v) for k, v in values.items()})


def _front_matter(raw: str, path: Path) -> tuple[dict[str, str], str]:
    if not raw.startswith("---\n"):
        raise ConfigError("prompt file has no front matter", where=str(path),
                          fix="start it with ---, name:, version:, role:, ---")
    head, sep, body = raw[4:].partition("\n---\n")
    if not sep:
        raise ConfigError("prompt front matter is not closed", where=str(path),
                          fix="end the front matter with a line '---'")
    meta: dict[str, str] = {}
    for line in head.splitlines():
        k, _, v = line.partition(":")
        if k.strip():
            meta[k.strip()] = v.strip()
    for k in ("name", "version"):
        if k not in meta:
            raise ConfigError(f"prompt front matter lacks {k!r}", where=str(path),
                              fix=f"add '{k}: ...' to the front matter")
    return meta, body


def load_prompt(name: str, folder: str | Path | None = None) -> Prompt:
    """A prompt by name from `folder` (default: this package)."""
    base = Path(folder) if folder is not None else PROMPTS_DIR
    path = base / f"{name}.md"
    if not path.is_file():
        raise ConfigError(f"no prompt {name!r}", where=str(path),
                          fix=f"prompts are: {', '.join(PROMPT_NAMES)} (or set agents.prompts_dir)")
    data = path.read_bytes()
    meta, body = _front_matter(data.decode("utf-8"), path)
    return Prompt(name=meta["name"], version=meta["version"], role=meta.get("role", ""),
                  text=body.strip() + "\n", sha256=hashlib.sha256(data).hexdigest(),
                  path=str(path))


def load_prompt_file(name: str, path: str | Path) -> Prompt:
    """A replacement for prompt `name` from any Markdown file (``worlds fork --prompt``)."""
    p = Path(path).expanduser()
    if name not in PROMPT_NAMES:
        raise ConfigError(f"no prompt named {name!r}", where=f"agents.prompts.{name}",
                          fix=f"prompts are: {', '.join(PROMPT_NAMES)}")
    if not p.is_file():
        raise ConfigError(f"prompt file {str(p)!r} not found", where=f"agents.prompts.{name}",
                          fix="pass an existing Markdown file (copy prompts/NAME.md and edit it)")
    data = p.read_bytes()
    meta, body = _front_matter(data.decode("utf-8"), p)
    return Prompt(name=name, version=meta["version"], role=meta.get("role", ""),
                  text=body.strip() + "\n", sha256=hashlib.sha256(data).hexdigest(), path=str(p))


def load_prompts(folder: str | Path | None = None,
                 overrides: dict[str, str] | None = None) -> dict[str, Prompt]:
    """Every role prompt; ``overrides`` (name -> file) replace single ones. A replacement may use
    only the placeholders the role fills in (it would fail at its first render otherwise)."""
    out = {n: load_prompt(n, folder) for n in PROMPT_NAMES}
    for name, path in (overrides or {}).items():
        new = load_prompt_file(name, path)
        extra = new.placeholders - out[name].placeholders
        if extra:
            raise ConfigError(f"prompt {name!r} uses unknown placeholders "
                              f"{', '.join('$' + x for x in sorted(extra))}", where=new.path,
                              fix="available: " + ", ".join(
                                  "$" + x for x in sorted(out[name].placeholders)))
        out[name] = new
    return out


def prompt_hashes(folder: str | Path | None = None) -> dict[str, str]:
    """name -> "v<version>:<sha256[:16]>" for checkpoint metadata."""
    return {n: f"v{p.version}:{p.sha256[:16]}" for n, p in load_prompts(folder).items()}


__all__ = ["PROMPT_NAMES", "PROMPTS_DIR", "Prompt", "load_prompt", "load_prompt_file",
           "load_prompts",
           "prompt_hashes"]
