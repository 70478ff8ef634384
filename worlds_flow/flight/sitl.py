"""Start and stop an ArduCopter SITL on loopback, the way ArduPilot users run it.

The binary is found through configuration (``perception.mavlink.sitl.ardupilot_binary``), then
``$ARDUPILOT_SITL``, then the shared bundle ``../shared/sitl/arducopter-4.6.2/arducopter`` beside
the checkout. It runs in a fresh temp dir (it writes ``eeprom.bin`` there) with the bundle's
``copter.parm`` (+ ``quiet.parm``: no dataflash logs, no terrain), ``-w`` (wiped parameters, so no
state leaks between runs), home at the mission start, and an instance number ``-I N`` whose TCP
port 5760+10N is free, so parallel tests and tools do not collide. Boot waits for the first TCP
client on SERIAL0, so `start` only waits for the listener; the caller connects. The process is
stopped by its own PID (SIGTERM, then SIGKILL) on every exit path, and gets SIGTERM from the
kernel if this process dies (PR_SET_PDEATHSIG).
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time
from pathlib import Path

from worlds_flow.errors import ConfigError, FlightError
from worlds_flow.flight.config import SITL_ENV
from worlds_flow.paths import shared_dir

BASE_PORT = 5760
MAX_INSTANCE = 60


def default_binary() -> Path | None:
    """The shared ArduCopter bundle's binary, when ../shared has it."""
    base = shared_dir()
    if base is None:
        return None
    p = base / "sitl" / "arducopter-4.6.2" / "arducopter"
    return p if p.is_file() else None


def find_binary(configured: str | None = None) -> Path:
    """The SITL binary (config, then $ARDUPILOT_SITL, then ../shared); ConfigError when none."""
    for src, val in (("perception.mavlink.sitl.ardupilot_binary", configured),
                     (f"${SITL_ENV}", os.environ.get(SITL_ENV))):
        if val:
            p = Path(val).expanduser()
            if not (p.is_file() and os.access(p, os.X_OK)):
                raise ConfigError(f"SITL binary {str(p)!r} is not an executable file", where=src,
                                  fix="point it at an arducopter SITL build (see the README)")
            return p
    p = default_binary()
    if p is None:
        raise ConfigError(
            "no ArduCopter SITL binary found",
            where=f"perception.mavlink.sitl.ardupilot_binary / ${SITL_ENV}",
            fix="build one with ArduPilot's `./waf configure --board sitl && ./waf copter` and "
            f"set {SITL_ENV}=.../build/sitl/bin/arducopter, or fly a vehicle with --connect URL",
        )
    return p


def defaults_files(binary: Path) -> list[Path]:
    """copter.parm (+ quiet.parm) beside the binary, else the ArduPilot source tree's copy."""
    here = binary.parent
    out = [p for p in (here / "copter.parm", here / "quiet.parm") if p.is_file()]
    if not out:
        tree = binary.parents[3] if len(binary.parents) > 3 else here
        p = tree / "Tools" / "autotest" / "default_params" / "copter.parm"
        out = [p] if p.is_file() else []
    return out


def _port_free(port: int) -> bool:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        try:
            s.bind(("127.0.0.1", port))
        except OSError:
            return False
    # the other SERIAL ports of the instance (5762, 5763) must be free too
    for extra in (2, 3):
        with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
            try:
                s.bind(("127.0.0.1", port + extra))
            except OSError:
                return False
    return True


def free_instance(start: int | None = None) -> int:
    """An instance N whose ports 5760+10N(+2, +3) are free; starts from a PID-derived N so
    parallel test processes rarely probe the same one."""
    first = (os.getpid() % MAX_INSTANCE) if start is None else start
    for k in range(MAX_INSTANCE):
        n = (first + k) % MAX_INSTANCE
        if _port_free(BASE_PORT + 10 * n):
            return n
    raise FlightError("no free SITL instance (ports 5760..6360 all in use)", where="sitl -I",
                      fix="stop other SITL instances")


def _listening(port: int) -> bool:
    """True if something LISTENs on TCP ``port`` (from /proc, without connecting: the first
    client SITL sees must be the flight's own)."""
    want = f"{port:04X}"
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        with contextlib.suppress(OSError), open(table) as f:
            next(f, None)
            for line in f:
                parts = line.split()
                if len(parts) > 3 and parts[3] == "0A" and parts[1].rsplit(":", 1)[1] == want:
                    return True
    return False


def _die_with_parent() -> None:  # runs in the child, before exec
    with contextlib.suppress(Exception):
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG


class Sitl:
    """One SITL process. ``with Sitl(...) as s: connect(s.url)``; stopped by PID on exit."""

    def __init__(self, home: tuple[float, float, float, float], *, speedup: float = 10.0,
                 binary: str | Path | None = None, instance: int | None = None,
                 keep_with_parent: bool = True, params: dict[str, float] | None = None) -> None:
        self.binary = find_binary(str(binary) if binary else None)
        self.home = home
        self.speedup = speedup
        self.instance = instance
        self.keep_with_parent = keep_with_parent
        self.params = dict(params or {})  # extra defaults, e.g. SIM_WIND_SPD, BATT_CAPACITY
        self.proc: subprocess.Popen[bytes] | None = None
        self.workdir: Path | None = None

    @property
    def port(self) -> int:
        return BASE_PORT + 10 * (self.instance or 0)

    @property
    def url(self) -> str:
        return f"tcp:127.0.0.1:{self.port}"

    @property
    def pid(self) -> int | None:
        return self.proc.pid if self.proc else None

    def command(self) -> list[str]:
        lat, lon, alt, yaw = self.home
        cmd = [str(self.binary), "--model", "+", "--speedup", f"{self.speedup:g}",
               f"-I{self.instance}", "-w", "--home", f"{lat:.7f},{lon:.7f},{alt:g},{yaw:g}"]
        files = defaults_files(self.binary)
        if self.params and self.workdir is not None:
            extra = self.workdir / "extra.parm"
            extra.write_text("".join(f"{k} {v:g}\n" for k, v in self.params.items()))
            files.append(extra)
        if files:
            cmd += ["--defaults", ",".join(str(p) for p in files)]
        return cmd

    def start(self, timeout_s: float = 30.0) -> Sitl:
        if self.instance is None:
            self.instance = free_instance()
        self.workdir = Path(tempfile.mkdtemp(prefix=f"worlds-sitl-{self.instance}-"))
        log = open(self.workdir / "sitl.log", "wb")  # noqa: SIM115 (closed in stop via the fd)
        try:
            self.proc = subprocess.Popen(
                self.command(), cwd=self.workdir, stdout=log, stderr=subprocess.STDOUT,
                stdin=subprocess.DEVNULL,
                preexec_fn=_die_with_parent if self.keep_with_parent else None,
                # its own session: a terminal's Ctrl-C goes to `worlds fly` (which lands the
                # vehicle first), not straight to the simulator
                start_new_session=True)
        finally:
            log.close()
        end = time.monotonic() + timeout_s
        while not _listening(self.port):
            if self.proc.poll() is not None:
                tail = self.log_tail()
                self.stop()
                raise FlightError(f"SITL exited at start (rc {self.proc.returncode}): {tail}",
                                  where=str(self.binary), fix="run the command by hand to see why")
            if time.monotonic() > end:
                self.stop()
                raise FlightError(f"SITL did not listen on 127.0.0.1:{self.port} in "
                                  f"{timeout_s:.0f} s", where=str(self.binary),
                                  fix="check the machine's load, or pick another -I instance")
            time.sleep(0.05)
        return self

    def log_tail(self, n: int = 600) -> str:
        try:
            return (self.workdir / "sitl.log").read_bytes()[-n:].decode("utf8", "replace")  # type: ignore[operator]
        except (OSError, TypeError):
            return ""

    def running(self) -> bool:
        return self.proc is not None and self.proc.poll() is None

    def stop(self) -> int | None:
        """SIGTERM by PID, SIGKILL after 5 s; remove the temp dir. Safe to call twice."""
        p = self.proc
        if p is not None and p.poll() is None:
            p.send_signal(signal.SIGTERM)
            try:
                p.wait(5)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(5)
        if self.workdir is not None:
            shutil.rmtree(self.workdir, ignore_errors=True)
            self.workdir = None
        return p.returncode if p is not None else None

    def __enter__(self) -> Sitl:
        return self.start() if self.proc is None else self

    def __exit__(self, *exc: object) -> None:
        self.stop()
