"""A loopback OpenAI-compatible stub (real HTTP on 127.0.0.1) for what a small model cannot do:
native tool calls, image content parts, 429/500, malformed JSON, context overflow. Each request
takes the next scripted answer and is recorded (its JSON body)."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any

Answer = tuple[int, dict[str, Any]] | Callable[[dict[str, Any]], tuple[int, dict[str, Any]]]


def chat(content: str = "", tool_calls: list[dict[str, Any]] | None = None, *,
         prompt_tokens: int = 50, completion_tokens: int = 10, cached: int = 0,
         finish: str | None = None) -> tuple[int, dict[str, Any]]:
    """A 200 chat completion as an OpenAI-compatible server sends it (usage included)."""
    msg: dict[str, Any] = {"role": "assistant", "content": content}
    if tool_calls:
        msg["content"] = None
        msg["tool_calls"] = [{"id": f"call_{i}", "type": "function", "function": {
            "name": c["name"], "arguments": json.dumps(c["args"])}} for i, c in
            enumerate(tool_calls)]
    return 200, {"id": "stub", "object": "chat.completion", "created": 0, "model": "stub",
                 "choices": [{"index": 0, "message": msg,
                              "finish_reason": finish or ("tool_calls" if tool_calls else "stop")}],
                 "usage": {"prompt_tokens": prompt_tokens, "completion_tokens": completion_tokens,
                           "total_tokens": prompt_tokens + completion_tokens,
                           "prompt_tokens_details": {"cached_tokens": cached}}}


def error(status: int, message: str, **extra: Any) -> tuple[int, dict[str, Any]]:
    return status, {"error": {"code": status, "message": message, **extra}}


class StubServer:
    def __init__(self) -> None:
        self.answers: list[Answer] = []
        self.requests: list[dict[str, Any]] = []
        stub = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *a: Any) -> None:  # quiet
                pass

            def do_POST(self) -> None:  # noqa: N802 - http.server's name
                body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
                stub.requests.append(body)
                if not stub.answers:
                    status, doc = error(500, "stub script exhausted")
                else:
                    a = stub.answers.pop(0)
                    status, doc = a(body) if callable(a) else a
                data = json.dumps(doc).encode()
                self.send_response(status)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)

    @property
    def base_url(self) -> str:
        return f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"

    def script(self, *answers: Answer) -> StubServer:
        self.answers = list(answers)
        self.requests = []
        return self

    def received(self, n: int, within_s: float = 10.0) -> int:
        """How many requests the stub has recorded, waiting (bounded) until there are ``n``: a
        client that gave up before a loaded handler thread read its request has still sent it."""
        end = time.monotonic() + within_s
        while len(self.requests) < n and time.monotonic() < end:
            time.sleep(0.02)
        return len(self.requests)

    def __enter__(self) -> StubServer:
        self.thread.start()
        return self

    def __exit__(self, *exc: Any) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()
        self.thread.join(timeout=5)
