"""One way to write files the project produces: atomically (a temp file beside the target, fsync,
rename), so a full disk or a kill leaves the old file or none, never a truncated one; and JSON that
is always valid JSON (no bare ``NaN`` / ``Infinity``: non-finite numbers become ``null``).

Any writer of a run folder, a plan, a report or an image goes through here.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from pathlib import Path
from typing import Any


def finite(obj: Any) -> Any:
    """``obj`` with every non-finite float replaced by None (recursively; tuples become lists)."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: finite(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [finite(v) for v in obj]
    if hasattr(obj, "item") and callable(obj.item) and getattr(obj, "shape", None) == ():
        return finite(obj.item())  # numpy scalars
    return obj


def dumps_json(obj: Any, **kw: Any) -> str:
    """json.dumps that never writes NaN/Infinity (``allow_nan=False`` after `finite`)."""
    kw.setdefault("default", str)
    if hasattr(obj, "model_dump"):
        obj = obj.model_dump(mode="json")
    return json.dumps(finite(obj), allow_nan=False, **kw)


def check_output_path(path: str | Path, *, where: str) -> Path:
    """A file path a user named for output: its folder must exist and be writable (a typo in a
    folder name is refused, not created), and it must not be a folder itself."""
    from worlds_flow.errors import ConfigError

    p = Path(path)
    parent = p.parent if str(p.parent) else Path(".")
    if p.is_dir():
        raise ConfigError(f"{p} is a folder", where=where, fix="name a file inside it")
    if not parent.is_dir():
        raise ConfigError(f"folder {parent} does not exist", where=where,
                          fix=f"create it first (mkdir -p {parent}) or pick another path")
    if not os.access(parent, os.W_OK):
        raise ConfigError(f"folder {parent} is not writable", where=where,
                          fix="pick a folder you can write to")
    return p


def _read_umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


_UMASK = _read_umask()  # read once at import: os.umask can only be read by setting it


def atomic_write_bytes(path: str | Path, data: bytes, *, sync: bool = True) -> Path:
    """Write beside the target and rename over it, so a crash or a full disk never leaves a partial
    file. The file gets the mode a plain ``open`` would give (0666 less the umask): mkstemp's 0600
    would make reports and results unreadable to the rest of a lab. ``sync=False`` skips the
    fsync: still whole-or-old after a killed process (the rename), not after a power loss; for
    snapshots rewritten at every step, which are as durable as the checkpoints beside them."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=p.parent)
    try:
        os.fchmod(fd, 0o666 & ~_UMASK)
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            if sync:
                os.fsync(f.fileno())
        os.replace(tmp, p)
    except BaseException:
        with _quiet():
            os.unlink(tmp)
        raise
    return p


def atomic_write_text(path: str | Path, text: str, *, sync: bool = True) -> Path:
    return atomic_write_bytes(path, text.encode("utf-8"), sync=sync)


def write_json(path: str | Path, obj: Any, **kw: Any) -> Path:
    """``obj`` as finite JSON, atomically (``indent=2`` unless told otherwise), newline-ended."""
    kw.setdefault("indent", 2)
    return atomic_write_text(path, dumps_json(obj, **kw) + "\n")


class _quiet:
    def __enter__(self) -> None:
        return None

    def __exit__(self, *exc: Any) -> bool:
        return exc[0] is not None and issubclass(exc[0], OSError)
