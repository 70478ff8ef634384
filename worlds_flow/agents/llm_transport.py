"""One model request, made robust: retries, clear errors, accounting and the reply journal.

- Retries: connection errors, timeouts, 429 and 5xx are retried at most ``agents.max_retries``
  times with exponential backoff and full jitter; the attempt count goes into the trace. One
  attempt waits at most ``agents.timeout_s`` for the whole reply, so one call at most
  (max_retries + 1) x timeout_s plus the backoffs; a server slower than timeout_s on every
  attempt is a `ServiceError` that says so (raise timeout_s), not "unreachable". Other 4xx
  (wrong model name, bad key) stop the run with a `ServiceError` saying what the server answered;
  a prompt longer than the server's window is a `ContextOverflowError` naming both sizes.
- Accounting: prompt / completion / cached-prompt tokens as the server reports them (OpenAI
  ``usage``, llama.cpp ``prompt_tokens_details.cached_tokens``), wall time, per role and per stage.
- Journal: every reply is appended (fsync) to the run folder's ``model_calls.jsonl``, keyed by a
  hash of the request. When a crashed run resumes, LangGraph re-runs the interrupted node; its
  requests are identical up to the one that was in flight, so they are answered from the journal
  and only that call is sent to the server again.
"""

from __future__ import annotations

import hashlib
import json
import os
import random
import threading
import time
from collections import defaultdict, deque
from collections.abc import Callable
from pathlib import Path
from typing import Any

from worlds_flow.agents.base import AgentsConfig, Usage
from worlds_flow.errors import ContextOverflowError, ServiceError

JOURNAL = "model_calls.jsonl"
# Test hook (like KILL_AT_STOP_ENV): SIGKILL this process when the Nth request sent to the server
# in this process has been answered but before its reply is journaled, i.e. during that call.
KILL_AT_CALL_ENV = "WORLDS_KILL_AT_MODEL_CALL"
Trace = Callable[..., None]


def _msg_dict(m: Any) -> dict[str, Any]:
    d: dict[str, Any] = {"type": getattr(m, "type", type(m).__name__), "content": m.content}
    if getattr(m, "tool_calls", None):
        d["tool_calls"] = [{"name": c["name"], "args": c.get("args"), "id": c.get("id")}
                           for c in m.tool_calls]
    if getattr(m, "tool_call_id", None):
        d["tool_call_id"] = m.tool_call_id
    return d


def request_key(model_name: str, messages: list[Any], params: dict[str, Any]) -> str:
    """A stable hash of one request: model, messages (text, images, tool calls) and parameters."""
    doc = json.dumps({"model": model_name, "params": params,
                      "messages": [_msg_dict(m) for m in messages]}, sort_keys=True, default=str)
    return hashlib.sha256(doc.encode("utf-8")).hexdigest()


def usage_of(ai: Any) -> dict[str, int]:
    """prompt / completion / cached tokens of a reply, from what the server reported."""
    meta = getattr(ai, "usage_metadata", None) or {}
    details = meta.get("input_token_details") or {}
    cached = details.get("cache_read")
    if cached is None:  # servers that only put it in the raw usage block
        raw = (getattr(ai, "response_metadata", None) or {}).get("token_usage") or {}
        cached = (raw.get("prompt_tokens_details") or {}).get("cached_tokens")
    return {"prompt_tokens": int(meta.get("input_tokens", 0) or 0),
            "completion_tokens": int(meta.get("output_tokens", 0) or 0),
            "cached_tokens": int(cached or 0)}


def _status(e: BaseException) -> int | None:
    code = getattr(e, "status_code", None)
    if code is None:
        code = getattr(getattr(e, "response", None), "status_code", None)
    return int(code) if isinstance(code, int) else None


def _body(e: BaseException) -> dict[str, Any]:
    body = getattr(e, "body", None)
    if isinstance(body, dict):
        return body.get("error", body) if isinstance(body.get("error"), dict) else body
    return {}


_TRANSPORT_MODULES = ("openai", "httpx", "httpcore", "requests", "urllib3", "langchain_openai")


def _is_transport(e: BaseException) -> bool:
    """An HTTP / connection failure (the client libraries' error classes, wrapped or not)."""
    mods = {c.__module__.split(".")[0] for c in type(e).__mro__}
    return bool(mods & set(_TRANSPORT_MODULES)) or isinstance(e, ConnectionError | TimeoutError)


def _timed_out(e: BaseException) -> bool:
    """The server accepted the request but sent no reply within ``agents.timeout_s`` (openai's
    APITimeoutError, httpx's ReadTimeout, ...): slow, not unreachable."""
    return isinstance(e, TimeoutError) or any("Timeout" in c.__name__ for c in type(e).__mro__)


def _retryable(e: BaseException) -> bool:
    code = _status(e)
    if code is None:  # connection refused / reset, read timeout
        return True
    return code in (408, 409, 429) or code >= 500


class ModelSession:
    """Shared by the three roles of one backend: transport policy, journal, trace, usage."""

    def __init__(self, cfg: AgentsConfig, usage: Usage, *, sleep: Callable[[float], None] =
                 time.sleep, rng: random.Random | None = None,
                 kill: Callable[[], None] | None = None) -> None:
        self.cfg = cfg
        self.usage = usage
        self.trace: Trace | None = None
        self.journal: Path | None = None
        self._replay: dict[str, deque[dict[str, Any]]] = defaultdict(deque)
        self._lock = threading.Lock()
        self._sleep = sleep
        self._rng = rng or random.Random(0x5EED)
        self.where = cfg.base_url or cfg.model_provider
        self._sent = 0
        self._kill = kill or (lambda: os.kill(os.getpid(), 9))

    # --- run binding -------------------------------------------------------------------------
    def attach(self, root: Path, trace: Trace | None) -> None:
        """Bind to a run folder: load its journal, whose replies answer the requests of the tasks
        an earlier process did not finish (those are counted when replayed: the killed attempt's
        counts are replaced by the re-run's, see `Usage.merge_snapshots`)."""
        self.trace = trace
        self.journal = Path(root) / JOURNAL
        self._replay.clear()
        if not self.journal.is_file():
            return
        for ln in self.journal.read_text(encoding="utf-8").splitlines():
            try:
                e = json.loads(ln)
            except json.JSONDecodeError:  # a line cut by kill -9
                continue
            self._replay[e["key"]].append(e)

    def _account(self, e: dict[str, Any]) -> None:
        """Count one request sent to the server (a journal entry: live, or replayed on resume)."""
        u = e.get("usage") or {}
        self.usage.add(e["role"], stage=e.get("stage"), requests=1,
                       input_tokens=u.get("prompt_tokens", 0),
                       output_tokens=u.get("completion_tokens", 0),
                       cached_tokens=u.get("cached_tokens", 0),
                       latency_s=e.get("latency_s", 0.0), retries=max(0, e.get("attempts", 1) - 1))

    def _journal_reply(self, e: dict[str, Any]) -> None:
        """Count the reply and append it to the journal in one step under the lock: parallel
        Reasoners' replies are numbered without a lost count, and the kill hook at the Nth finds
        exactly the N-1 before it on disk."""
        line = json.dumps(e, default=str) + "\n"
        with self._lock:
            self._sent += 1
            if os.environ.get(KILL_AT_CALL_ENV) == str(self._sent):
                self._kill()
            if self.journal is None:
                return
            with self.journal.open("a", encoding="utf-8") as f:
                f.write(line)
                f.flush()
                os.fsync(f.fileno())

    # --- one request -------------------------------------------------------------------------
    def invoke(self, runner: Any, messages: list[Any], *, role: str, stage: str, mode: str,
               model_name: str, params: dict[str, Any] | None = None,
               agent: str | None = None) -> Any:
        """Send one request (or answer it from the journal); account and trace it."""
        from langchain_core.messages import AIMessage

        params = dict(params or {})
        key = request_key(model_name, messages, {**params, "mode": mode})
        with self._lock:
            hit = self._replay[key].popleft() if self._replay.get(key) else None
        if hit is not None:
            r = hit["reply"]
            ai = AIMessage(content=r.get("content", ""), tool_calls=[
                {"name": c["name"], "args": c.get("args") or {}, "id": c.get("id"),
                 "type": "tool_call"} for c in r.get("tool_calls", [])])
            self._account(hit)  # sent once, by the process that was killed
            self.usage.add(role, stage=stage, replayed=1)
            self._trace(role=role, stage=stage, agent=agent, mode=mode, replayed=True,
                        attempts=0, usage=hit.get("usage"), latency_s=0.0, key=key[:16])
            return ai
        attempts = 0
        t0 = time.perf_counter()
        while True:
            attempts += 1
            try:
                ai = runner.invoke(messages)
                break
            except Exception as e:
                if not _is_transport(e):
                    raise
                self._fail(e, role=role, stage=stage, attempts=attempts, messages=messages)
                delay = self.cfg.retry_backoff_s * (2 ** (attempts - 1))
                self._sleep(self._rng.uniform(0.5 * delay, delay))  # bounded, jittered
        dt = time.perf_counter() - t0
        u = usage_of(ai)
        entry = {"key": key, "role": role, "stage": stage, "agent": agent, "mode": mode,
                 "model": model_name,
                 "attempts": attempts, "latency_s": round(dt, 4), "usage": u,
                 "reply": {"content": ai.content if isinstance(ai.content, str) else
                           json.dumps(ai.content),
                           "tool_calls": [{"name": c["name"], "args": c.get("args"),
                                           "id": c.get("id")}
                                          for c in (getattr(ai, "tool_calls", None) or [])]}}
        self._journal_reply(entry)
        self._account(entry)
        self.usage.add(role, stage=stage,
                       tool_calls=len(getattr(ai, "tool_calls", None) or []))
        self._trace(role=role, stage=stage, agent=agent, mode=mode, replayed=False,
                    attempts=attempts, usage=u, latency_s=round(dt, 4), key=key[:16])
        return ai

    def _trace(self, **entry: Any) -> None:
        if self.trace is not None:
            self.trace("model_call", **entry)

    def _fail(self, e: BaseException, *, role: str, stage: str, attempts: int,
              messages: list[Any]) -> None:
        """Raise the clear error for `e`, or return to retry it."""
        code = _status(e)
        body = _body(e)
        msg = str(body.get("message") or e).strip().splitlines()[0][:300]
        where = f"{role}.{stage} -> {self.where}"
        if body.get("type") == "exceed_context_size_error" or "context" in msg.lower() and (
                code == 400 and ("exceed" in msg.lower() or "length" in msg.lower())):
            n_prompt, n_ctx = body.get("n_prompt_tokens"), body.get("n_ctx")
            chars = sum(len(str(getattr(m, "content", ""))) for m in messages)
            raise ContextOverflowError(
                f"the prompt ({n_prompt or '?'} tokens, {chars} characters in {len(messages)} "
                f"messages) exceeds the server's context window ({n_ctx or '?'} tokens per slot)",
                where=where, fix="start the server with a larger context (worlds model serve "
                "--ctx N; llama.cpp splits it across --parallel slots) or lower the turn caps")
        if self.trace is not None:
            self.trace("model_error", role=role, stage=stage, error=msg, status=code,
                       attempt=attempts,
                       retrying=_retryable(e) and attempts <= self.cfg.max_retries)
        if code is not None and not _retryable(e):
            raise ServiceError(f"the model server answered HTTP {code}: {msg}", where=where,
                               fix="check agents.model (GET /v1/models lists the served names), "
                               "agents.base_url and the key in agents.api_key_env")
        if attempts > self.cfg.max_retries and code is None and _timed_out(e):
            raise ServiceError(
                f"the model server sent no reply within agents.timeout_s = "
                f"{self.cfg.timeout_s:g} s, {attempts} times: it accepts the request but "
                f"answers slower than that (a loaded CPU, a long prompt, up to agents.max_tokens "
                f"= {self.cfg.max_tokens} tokens to generate)", where=where,
                fix="raise agents.timeout_s (--set agents.timeout_s=600; one call waits at most "
                "(agents.max_retries + 1) x agents.timeout_s), or lower agents.max_tokens or the "
                "server's load, then `worlds resume RUN` continues from the last checkpoint")
        if attempts > self.cfg.max_retries:
            what = (f"the model server answered HTTP {code} {attempts} times: {msg}" if code else
                    f"the model server is unreachable after {attempts} attempts "
                    f"({type(e).__name__}: {msg})")
            raise ServiceError(what, where=where,
                               fix="start it (worlds model serve) or fix agents.base_url, then "
                               "`worlds resume RUN` continues from the last checkpoint")


__all__ = ["JOURNAL", "KILL_AT_CALL_ENV", "ModelSession", "request_key", "usage_of"]
