"""Credentials out of anything the project writes or prints (config.yaml copies, checkpoint
metadata, messages): a DSN or URL keeps its scheme, user, host, port and path, and loses its
password (``user:pw@`` -> ``user@``) and secret-looking query parameters. A DSN written that way
still connects when libpq finds the password itself (``PGPASSWORD`` or ``~/.pgpass``)."""

from __future__ import annotations

import re

_USERINFO = re.compile(r"(?P<pre>[A-Za-z][A-Za-z0-9+.-]*://[^:@/\s]*):[^@/\s]*@")
_SECRET_PARAM = re.compile(
    r"(?P<sep>[?&;])(?:password|passwd|pwd|secret|token|api[_-]?key|access[_-]?key|sslpassword)"
    r"=[^&\s;]*",
    re.IGNORECASE,
)
_KV_PASSWORD = re.compile(r"\bpassword\s*=\s*(?:'[^']*'|\S+)\s*", re.IGNORECASE)


def redact(text: str) -> str:
    """``postgresql://u:pw@h/db?sslpassword=x&a=1`` -> ``postgresql://u@h/db?a=1``; libpq
    key/value strings (``host=h password=pw``) lose their password too."""
    out = _USERINFO.sub(lambda m: f"{m['pre']}@", text)
    out = _SECRET_PARAM.sub(lambda m: m["sep"] if m["sep"] == "?" else "", out)
    out = out.replace("?&", "?").rstrip("?")
    if "://" not in out:
        out = _KV_PASSWORD.sub("", out).strip()
    return out


def has_secret(text: str) -> bool:
    return redact(text) != text
