"""The wheel's package list must name every package folder: an editable install finds a missing
subpackage anyway (through its parent's path), a regular `pip install .` does not, so a missing
entry only breaks users (worlds_flow.agents.reading was missing this way)."""

from __future__ import annotations

import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _package_folders() -> set[str]:
    cfg = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    found: set[str] = set()
    for dotted, folder in cfg["package-dir"].items():
        base = ROOT / folder
        for init in base.rglob("__init__.py"):
            rel = init.parent.relative_to(base)
            parts = [p for p in rel.parts if p]
            if any(p.startswith((".", "__")) for p in parts):
                continue
            found.add(".".join([dotted, *parts]))
    return found


def test_every_package_folder_is_in_the_wheel() -> None:
    cfg = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    listed = set(cfg["packages"])
    folders = _package_folders()
    assert folders - listed == set(), "add these to [tool.setuptools] packages"
    assert listed - folders == set(), "these listed packages have no folder"
