"""A real PostgreSQL server for tests: Debian's binaries, its own non-root user, a temp data dir,
TCP on 127.0.0.1 only (a free port) and unix sockets inside the temp dir. Started by the test
set-up, stopped by PID afterwards.

PostgreSQL refuses to run as root: as root the server runs as the Debian ``postgres`` system user
(created by the package) through ``subprocess.Popen(user=...)``, so the PID we hold is the
postmaster's own; otherwise it runs as the current user.
"""

from __future__ import annotations

import glob
import os
import pwd
import shutil
import signal
import socket
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

SERVER_USER = "postgres"  # the Debian package's system user
SUPERUSER = "worlds"  # the database role initdb creates (trust auth, loopback only)
START_TIMEOUT_S = 60.0
STOP_TIMEOUT_S = 30.0


def find_bindir() -> Path | None:
    """The directory holding initdb and postgres (Debian keeps them out of PATH)."""
    for cand in sorted(glob.glob("/usr/lib/postgresql/*/bin"), reverse=True):
        if (Path(cand) / "initdb").is_file() and (Path(cand) / "postgres").is_file():
            return Path(cand)
    initdb = shutil.which("initdb")
    if initdb:
        real = Path(initdb).resolve().parent
        if (real / "postgres").is_file():
            return real
    return None


def unavailable_reason() -> str | None:
    """Why no server can be started here (None when one can)."""
    if find_bindir() is None:
        return "PostgreSQL server binaries are absent (apt-get install postgresql; CI installs it)"
    if os.geteuid() == 0:
        try:
            pwd.getpwnam(SERVER_USER)
        except KeyError:
            return f"running as root and there is no {SERVER_USER!r} system user to run the server"
    try:
        import psycopg  # noqa: F401
    except ImportError:
        return "psycopg is not installed (pip install 'worlds-flow[postgres]')"
    return None


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@dataclass
class PgServer:
    root: Path
    port: int
    proc: subprocess.Popen[bytes] | None = None
    log: Path = field(init=False)

    def __post_init__(self) -> None:
        self.log = self.root / "server.log"

    @property
    def pid(self) -> int | None:
        return self.proc.pid if self.proc else None

    def dsn(self, dbname: str = "postgres") -> str:
        return f"postgresql://{SUPERUSER}@127.0.0.1:{self.port}/{dbname}"

    def create_database(self, name: str) -> str:
        """A fresh database on this server; returns its DSN."""
        import psycopg

        with psycopg.connect(self.dsn(), autocommit=True) as conn:
            conn.execute(f'DROP DATABASE IF EXISTS "{name}"')
            conn.execute(f'CREATE DATABASE "{name}"')
        return self.dsn(name)

    def log_tail(self, n: int = 4000) -> str:
        try:
            return self.log.read_text(errors="replace")[-n:]
        except OSError:
            return ""

    def stop(self) -> None:
        """Fast shutdown (SIGINT) by PID, SIGKILL if it does not go in time; then remove the dir."""
        if self.proc is not None and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout=STOP_TIMEOUT_S)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(timeout=STOP_TIMEOUT_S)
        self.proc = None
        shutil.rmtree(self.root, ignore_errors=True)


def _as_server_user() -> dict[str, object]:
    if os.geteuid() != 0:
        return {}
    pw = pwd.getpwnam(SERVER_USER)
    return {"user": pw.pw_uid, "group": pw.pw_gid, "extra_groups": []}


def start_server() -> PgServer:
    """initdb into a fresh temp dir and start the postmaster; returns once it accepts clients."""
    import psycopg

    bindir = find_bindir()
    assert bindir is not None, unavailable_reason()
    who = _as_server_user()
    root = Path(tempfile.mkdtemp(prefix="worlds-pg-"))
    data, sock = root / "data", root / "sock"
    sock.mkdir()
    if who:
        for p in (root, sock):
            os.chown(p, int(who["user"]), int(who["group"]))  # type: ignore[call-overload]
    env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "LC_ALL": "C.UTF-8", "HOME": str(root)}
    init = subprocess.run(
        [str(bindir / "initdb"), "-D", str(data), "-U", SUPERUSER, "--auth=trust",
         "-E", "UTF8", "--no-sync", "--no-instructions"],
        env=env, capture_output=True, text=True, timeout=120, cwd=root, **who,  # type: ignore[arg-type]
    )
    if init.returncode != 0:
        shutil.rmtree(root, ignore_errors=True)
        raise RuntimeError(f"initdb failed: {init.stderr[-2000:]}")
    server = PgServer(root=root, port=free_port())
    # fsync off: a test server's durability against power loss is not under test; a client's
    # kill -9 (what the tests do) loses nothing either way.
    args = [
        str(bindir / "postgres"), "-D", str(data), "-h", "127.0.0.1", "-p", str(server.port),
        "-k", str(sock), "-c", "fsync=off", "-c", "full_page_writes=off",
        "-c", "max_connections=60", "-c", "shared_buffers=16MB", "-c", "logging_collector=off",
    ]
    with server.log.open("wb") as logf:
        server.proc = subprocess.Popen(  # type: ignore[call-overload]
            args, env=env, stdout=logf, stderr=subprocess.STDOUT, cwd=root,
            start_new_session=True, **who,
        )
    deadline = time.monotonic() + START_TIMEOUT_S
    while True:
        if server.proc.poll() is not None:
            tail = server.log_tail()
            server.stop()
            raise RuntimeError(f"postgres exited at start-up: {tail}")
        try:
            with psycopg.connect(server.dsn(), connect_timeout=2) as conn:
                conn.execute("SELECT 1")
            return server
        except psycopg.OperationalError:
            if time.monotonic() > deadline:
                tail = server.log_tail()
                server.stop()
                raise RuntimeError(f"postgres did not accept clients in time: {tail}") from None
            time.sleep(0.2)
