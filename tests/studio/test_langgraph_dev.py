"""LangGraph Studio's path, for real: `langgraph dev` started the way a researcher starts it (on
127.0.0.1, from langgraph.json), a demo mission run through langgraph-sdk's client with its events
streamed, the final state read back, and a thread interrupted before the Judge then resumed."""

from __future__ import annotations

import asyncio
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from collections import Counter
from pathlib import Path

import pytest

from worlds_flow.paths import REPO_ROOT

pytest.importorskip("langgraph_sdk", reason="langgraph-sdk not installed (extra: studio)")
pytest.importorskip("langgraph_api", reason="langgraph-cli[inmem] not installed (extra: studio)")

MISSION = "configs/missions/helsinki_yellow_suv.yaml"
READY_TIMEOUT_S = 90.0
RUN_TIMEOUT_S = 240.0


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _langgraph_cli() -> str:
    exe = Path(sys.executable).with_name("langgraph")
    found = str(exe) if exe.is_file() else shutil.which("langgraph")
    if not found:
        pytest.skip("the langgraph CLI is not installed (pip install -e '.[studio]')")
    return found


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory):
    """`langgraph dev` in a temp folder (its in-memory store writes .langgraph_api/ there),
    stopped by PID at the end; readiness is a bounded poll of /ok."""
    work = tmp_path_factory.mktemp("langgraph-dev")
    port = _free_port()
    env = {
        **os.environ,
        "WORLDS_RUNS": str(work / "runs"),
        "WORLDS_CACHE": str(work / "cache"),
        "LANGGRAPH_CLI_NO_ANALYTICS": "1",
        "LANGSMITH_TRACING": "false",
        "LANGCHAIN_TRACING_V2": "false",
    }
    cmd = [
        _langgraph_cli(),
        "dev",
        "--config",
        str(REPO_ROOT / "langgraph.json"),
        "--no-browser",
        "--no-reload",
        "--host",
        "127.0.0.1",
        "--port",
        str(port),
    ]
    log = (work / "server.log").open("w")
    proc = subprocess.Popen(
        cmd, cwd=work, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True
    )
    url = f"http://127.0.0.1:{port}"
    t0 = time.monotonic()
    try:
        while True:
            if proc.poll() is not None:
                pytest.fail(f"langgraph dev exited ({proc.returncode}):\n{_tail(work)}")
            try:
                with urllib.request.urlopen(f"{url}/ok", timeout=2) as r:
                    if r.status == 200:
                        break
            except OSError:
                pass
            if time.monotonic() - t0 > READY_TIMEOUT_S:
                pytest.fail(f"langgraph dev not ready in {READY_TIMEOUT_S:.0f} s:\n{_tail(work)}")
            time.sleep(0.3)
        yield {"url": url, "runs": work / "runs", "work": work, "ready_s": time.monotonic() - t0}
    finally:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)  # the session this test started, by its id
            proc.wait(timeout=10)
        log.close()


def _tail(work: Path, n: int = 4000) -> str:
    p = work / "server.log"
    return p.read_text(errors="replace")[-n:] if p.is_file() else ""


def _run(coro):
    return asyncio.run(asyncio.wait_for(coro, RUN_TIMEOUT_S))


def _trace_counts(runs: Path, thread_id: str) -> Counter[str]:
    p = runs / thread_id / "trace.jsonl"
    if not p.is_file():
        return Counter()
    out: Counter[str] = Counter()
    for ln in p.read_text().splitlines():
        try:
            out[json.loads(ln)["node"]] += 1
        except (json.JSONDecodeError, KeyError):  # a line being written right now
            continue
    return out


def test_stream_a_demo_mission_and_read_the_final_state(server) -> None:
    from langgraph_sdk import get_client

    from worlds_flow.runner import run_mission

    async def go():
        client = get_client(url=server["url"])
        assistants = await client.assistants.search(graph_id="worlds")
        assert assistants, "langgraph.json's graph 'worlds' is not served"
        # what Studio's context form shows: the StudioContext fields, all optional
        schemas = await client.assistants.get_schemas(assistants[0]["assistant_id"])
        ctx = schemas["context_schema"]
        assert set(ctx["properties"]) == {"mission", "instruction", "overrides"}
        assert not ctx.get("required")
        thread = await client.threads.create()
        nodes: list[str] = []
        async for ev in client.runs.stream(
            thread["thread_id"],
            "worlds",
            input={},
            context={"mission": MISSION},
            stream_mode="updates",
        ):
            assert ev.event != "error", ev.data
            if ev.event == "updates":
                nodes += [k for k in ev.data if not k.startswith("__")]
        state = await client.threads.get_state(thread["thread_id"])
        return thread["thread_id"], nodes, state

    thread_id, nodes, state = _run(go())
    counts = Counter(nodes)
    assert counts["reason"] == 5 and counts["retain"] == 1 and counts["finalize"] == 1
    assert counts["observe"] == counts["examine"] == counts["update"] >= 1
    assert nodes[-1] == "finalize" and state["next"] == []
    res = state["values"]["result"]
    # the same mission through the CLI's runner decides the same thing
    cli = run_mission(REPO_ROOT / MISSION, "studio-baseline")
    assert (res["status"], res["target_id"], res["stops"]) == (cli.status, cli.target_id, cli.stops)
    # perception wrote this thread's images into its own run folder
    assert len(list((server["runs"] / thread_id / "images").glob("*.png"))) == res["stops"]


def test_interrupted_thread_resumes_without_rerunning_finished_stages(server) -> None:
    from langgraph_sdk import get_client

    async def go():
        client = get_client(url=server["url"])
        thread = await client.threads.create()
        tid = thread["thread_id"]
        await client.runs.wait(
            tid,
            "worlds",
            input={},
            context={
                "mission": MISSION,
                "instruction": "Find the yellow SUV parked west of "
                "Helsingin päärautatieasema, the central railway station.",
            },
            interrupt_before=["judge"],
        )
        paused = await client.threads.get_state(tid)
        before = _trace_counts(server["runs"], tid)
        await client.runs.wait(
            tid,
            "worlds",
            input=None,
            context={
                "mission": MISSION,
                "instruction": "Find the yellow SUV parked west of "
                "Helsingin päärautatieasema, the central railway station.",
            },
        )
        final = await client.threads.get_state(tid)
        t = await client.threads.get(tid)
        return tid, paused, before, final, t

    tid, paused, before, final, thread = _run(go())
    assert paused["next"] == ["judge"] and paused["values"].get("result") is None
    assert before["judge"] == 0 and before["reason"] == 5
    after = _trace_counts(server["runs"], tid)
    # resuming ran only the Judge and finalize: nothing before the interrupt ran again
    assert {k: after[k] - before[k] for k in after if after[k] != before[k]} == {
        "judge": 1,
        "finalize": 1,
    }
    assert final["next"] == [] and final["values"]["result"]["status"] == "committed"
    assert thread["status"] == "idle"


def test_bad_mission_in_the_context_is_a_clear_run_error(server) -> None:
    from langgraph_sdk import get_client

    async def go():
        client = get_client(url=server["url"])
        thread = await client.threads.create()
        errors = []
        async for ev in client.runs.stream(
            thread["thread_id"], "worlds", input={}, context={"mission": "no/such/mission.yaml"}
        ):
            if ev.event == "error":
                errors.append(ev.data)
        return errors

    errors = _run(go())
    assert errors and "no/such/mission.yaml" in json.dumps(errors)


def test_run_cancelled_mid_tour_resumes_from_its_last_checkpoint(server) -> None:
    """A run stopped in flight (cancel with action=interrupt, as Studio's stop button does): the
    thread keeps its checkpoints; a new run with no input continues, finished stages stay done."""
    from langgraph_sdk import get_client

    runs = server["runs"]

    async def go():
        client = get_client(url=server["url"])
        thread = await client.threads.create()
        tid = thread["thread_id"]
        run = await client.runs.create(tid, "worlds", input={}, context={"mission": MISSION})
        t0 = time.monotonic()
        while _trace_counts(runs, tid)["observe"] < 1:
            assert time.monotonic() - t0 < 120, "the run never reached its first stop"
            await asyncio.sleep(0.05)
        await client.runs.cancel(tid, run["run_id"], wait=True, action="interrupt")
        stopped = await client.runs.get(tid, run["run_id"])
        paused = await client.threads.get_state(tid)
        await client.runs.wait(tid, "worlds", input=None, context={"mission": MISSION})
        final = await client.threads.get_state(tid)
        return tid, stopped, paused, final

    tid, stopped, paused, final = _run(go())
    assert stopped["status"] == "interrupted"
    assert paused["next"] and paused["values"].get("result") is None
    counts = _trace_counts(runs, tid)
    # stages finished before the cancel never ran again; at most the task in flight re-ran
    assert (counts["reason"], counts["retain"], counts["tour"]) == (5, 1, 1)
    res = final["values"]["result"]
    assert final["next"] == [] and res["status"] == "committed"
    assert res["stops"] <= counts["observe"] <= res["stops"] + 1
