"""A real two-node Ray cluster on loopback, started the way a lab starts one: ``ray start --head``
then ``ray start --address`` for one more worker node, each with one CPU, a small object store,
no dashboard, every port chosen free (two nodes share this host, and other Ray users may too).

Each ``ray start --block`` runs in its own session; stopping sends SIGTERM, then SIGKILL, to the
processes of those two sessions only (never ``ray stop``, which ends every Ray process on the
machine).
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from tests.scale.pg_server import free_port

OBJECT_STORE_BYTES = 80 * 1024 * 1024
JOIN_TIMEOUT_S = 180.0


def ray_cli() -> Path | None:
    p = Path(sys.executable).with_name("ray")
    return p if p.is_file() else (Path(shutil.which("ray")) if shutil.which("ray") else None)


def _node_ports() -> list[str]:
    return [
        "--node-manager-port", str(free_port()),
        "--object-manager-port", str(free_port()),
        "--dashboard-agent-listen-port", str(free_port()),
        "--dashboard-agent-grpc-port", str(free_port()),
        "--runtime-env-agent-port", str(free_port()),
        "--metrics-export-port", str(free_port()),
    ]


def _session_pids(sids: set[int]) -> list[int]:
    out = []
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            stat = (d / "stat").read_text()
        except OSError:
            continue
        fields = stat[stat.rindex(")") + 2:].split()
        if int(fields[3]) in sids:  # field 6 of /proc/PID/stat: session id
            out.append(int(d.name))
    return out


@dataclass
class RayCluster:
    root: Path
    port: int
    procs: list[subprocess.Popen[bytes]] = field(default_factory=list)

    @property
    def address(self) -> str:
        return f"127.0.0.1:{self.port}"

    def pids(self) -> list[int]:
        return _session_pids({p.pid for p in self.procs})

    def log_tail(self, n: int = 3000) -> str:
        return "".join((self.root / f"node{i}.log").read_text(errors="replace")[-n:]
                       for i in range(len(self.procs)) if (self.root / f"node{i}.log").exists())

    def _start(self, args: list[str], env: dict[str, str]) -> None:
        i = len(self.procs)
        with (self.root / f"node{i}.log").open("wb") as log:
            self.procs.append(subprocess.Popen(
                [str(ray_cli()), "start", "--block", "--disable-usage-stats",
                 "--node-ip-address", "127.0.0.1", "--num-cpus", "1",
                 "--object-store-memory", str(OBJECT_STORE_BYTES), *_node_ports(), *args],
                env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True))

    def wait_nodes(self, n: int, env: dict[str, str]) -> None:
        """Block until ``n`` nodes are alive (asked from a throwaway driver process)."""
        code = (
            "import sys, time, ray\n"
            "ray.init(address=sys.argv[1], log_to_driver=False)\n"
            "t = time.monotonic() + float(sys.argv[3])\n"
            "while sum(x['Alive'] for x in ray.nodes()) < int(sys.argv[2]):\n"
            "    assert time.monotonic() < t, ray.nodes()\n"
            "    time.sleep(0.5)\n"
            "print('NODES-OK')\n"
        )
        out = subprocess.run([sys.executable, "-c", code, self.address, str(n),
                              str(JOIN_TIMEOUT_S)], env=env, capture_output=True, text=True,
                             timeout=JOIN_TIMEOUT_S + 60)
        if "NODES-OK" not in out.stdout:
            raise RuntimeError(f"cluster has < {n} nodes: {out.stderr[-2000:]}"
                               f"\n{self.log_tail()}")

    def stop(self) -> None:
        pids = self.pids()
        for sig, grace in ((signal.SIGTERM, 15.0), (signal.SIGKILL, 10.0)):
            for pid in pids:
                with contextlib.suppress(ProcessLookupError):
                    os.kill(pid, sig)
            deadline = time.monotonic() + grace
            while time.monotonic() < deadline and (pids := self.pids()):
                time.sleep(0.3)
            if not pids:
                break
        for p in self.procs:
            try:
                p.wait(timeout=5)
            except subprocess.TimeoutExpired:
                p.kill()
        shutil.rmtree(self.root, ignore_errors=True)


def start_cluster(env: dict[str, str]) -> RayCluster:
    """Head plus one worker node; returns once both are alive."""
    # Short: Ray puts unix sockets under the temp dir (107-byte path limit).
    root = Path(tempfile.mkdtemp(prefix="wr-", dir="/tmp"))
    cluster = RayCluster(root=root, port=free_port())
    try:
        cluster._start(["--head", "--port", str(cluster.port), "--include-dashboard", "false",
                        "--ray-client-server-port", str(free_port()),
                        "--temp-dir", str(root / "ray")], env)
        cluster.wait_nodes(1, env)
        cluster._start(["--address", cluster.address], env)
        cluster.wait_nodes(2, env)
    except BaseException:
        cluster.stop()
        raise
    return cluster
