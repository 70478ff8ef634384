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


def _folder(cfg: dict, dotted: str) -> Path:
    """A dotted package's folder through the longest ``package-dir`` entry that holds it."""
    base = max((k for k in cfg["package-dir"] if dotted == k or dotted.startswith(k + ".")),
               key=len)
    return ROOT / cfg["package-dir"][base] / Path(*dotted[len(base):].split(".")[1:])


def test_every_package_folder_is_in_the_wheel() -> None:
    cfg = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    listed = set(cfg["packages"])
    folders = _package_folders()
    assert folders - listed == set(), "add these to [tool.setuptools] packages"
    data_only = set(cfg.get("package-data", {}))  # folders of data files, listed with no __init__
    assert listed - folders - data_only == set(), "these listed packages have no folder"


def test_package_data_folders_are_listed_packages() -> None:
    """setuptools ships a folder of data files under a package but warns ('Package ... is absent
    from the `packages` configuration', to be ignored in a later release) unless the folder is a
    listed package with its own package-data entry: so no pattern reaches into a subfolder, and
    every package-data key is a listed package whose folder exists."""
    cfg = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    listed = set(cfg["packages"])
    for dotted, patterns in cfg.get("package-data", {}).items():
        assert dotted in listed, f"package-data names {dotted}, not a listed package"
        deeper = [p for p in patterns if "/" in p]
        assert not deeper, f"{dotted}: {deeper} reach into a subfolder; list it as a package"
        assert _folder(cfg, dotted).is_dir(), f"{dotted}: no folder {_folder(cfg, dotted)}"
