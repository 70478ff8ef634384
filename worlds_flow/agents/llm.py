"""The `llm` agent backend: chat models play Reasoner, Examiner and Judge (paper §III-C).

- Models: `langchain.chat_models.init_chat_model` (extra `llm`), any OpenAI-compatible server
  (SGLang, vLLM, llama.cpp via `worlds model serve`, ...) via ``base_url``, or a hosted provider;
  the key is read from ``api_key_env``. Tests inject their own `BaseChatModel`.
- Tool loops (`llm_loop`): ``native`` OpenAI tool calls or ``json`` schema-constrained turns, with
  the paper's turn caps, pydantic validation, pruning of unknown ids and bounded repair.
- Transport (`llm_transport`): bounded retries with backoff and jitter, clear errors, accounting
  from the server's usage fields, and the reply journal that lets a resumed run re-send only the
  call that was in flight.
- Roles (`llm_roles`), reply schemas (`llm_schemas`), Examiner images (`llm_views`).
- Fallback: with ``agents.fallback: heuristic`` (or per role) a role whose model still fails is
  answered by the heuristic role; each hand-over is a ``fallback`` trace entry and a count in
  result.json's usage, so a score is never silently a heuristic one.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from typing import Any

from worlds_flow.agents.base import AgentBackend, AgentsConfig, Usage
from worlds_flow.agents.llm_loop import parse_json_reply, run_tool_loop
from worlds_flow.agents.llm_roles import LLMExaminer, LLMJudge, LLMReasoner
from worlds_flow.agents.llm_schemas import GroundOut
from worlds_flow.agents.llm_transport import ModelSession
from worlds_flow.agents.llm_views import encode_png, set_of_mark_views
from worlds_flow.errors import AgentError, ConfigError
from worlds_flow.prompts import load_prompts


# --------------------------------------------------------------------------------------------
# Fallback: the heuristic role answers when the model's role fails (recorded)
# --------------------------------------------------------------------------------------------
class _Fallback:
    def __init__(self, primary: Any, backup: Any, role: str, session: ModelSession,
                 usage: Usage) -> None:
        self.primary, self.backup, self.role = primary, backup, role
        self.session, self.usage = session, usage

    def _call(self, method: str, *args: Any, **kwargs: Any) -> Any:
        try:
            return getattr(self.primary, method)(*args, **kwargs)
        except AgentError as e:
            self.usage.add(self.role, stage=f"fallback.{method}", fallbacks=1)
            if self.session.trace is not None:
                self.session.trace("fallback", role=self.role, method=method, to="heuristic",
                                   error=e.message.splitlines()[0][:400])
            return getattr(self.backup, method)(*args, **kwargs)


class FallbackReasoner(_Fallback):
    def plan(self, *a: Any, **k: Any) -> Any:
        return self._call("plan", *a, **k)

    def update(self, *a: Any, **k: Any) -> Any:
        return self._call("update", *a, **k)

    def revise(self, record: Any, errors: Sequence[str], sws: Any) -> Any:
        try:
            return self.primary.revise(record, errors, sws)
        except AgentError:  # the node boundary strips what is still unknown
            return record


class FallbackExaminer(_Fallback):
    def grade(self, **k: Any) -> Any:
        return self._call("grade", **k)


class FallbackJudge(_Fallback):
    def decide(self, **k: Any) -> Any:
        return self._call("decide", **k)


# --------------------------------------------------------------------------------------------
# Factory
# --------------------------------------------------------------------------------------------
def chat_model(cfg: AgentsConfig, model_name: str) -> Any:
    """A LangChain chat model from the config (needs the `llm` extra). Its own retries are off:
    `ModelSession` retries with backoff and records the attempts."""
    try:
        from langchain.chat_models import init_chat_model
    except ImportError as e:
        raise ConfigError("the llm backend needs LangChain", where="agents.backend",
                          fix="pip install 'worlds-flow[llm]'") from e
    key = os.environ.get(cfg.api_key_env)
    if key is None and cfg.base_url is None:
        raise ConfigError(f"no API key in ${cfg.api_key_env}", where="agents.api_key_env",
                          fix=f"export {cfg.api_key_env}=... or set agents.base_url to a local "
                          "OpenAI-compatible server")
    kwargs: dict[str, Any] = {"temperature": cfg.temperature, "max_tokens": cfg.max_tokens,
                              "timeout": cfg.timeout_s, "api_key": key or "EMPTY",
                              "max_retries": 0}
    if cfg.base_url:
        kwargs["base_url"] = cfg.base_url
    return init_chat_model(model_name, model_provider=cfg.model_provider, **kwargs)


def make_llm_agents(cfg: AgentsConfig, *, chat_model_for: Callable[[str], Any] | None = None,
                    chat_model_obj: Any = None, session: ModelSession | None = None
                    ) -> AgentBackend:
    """The llm backend. ``chat_model_obj`` (one model for all roles) or ``chat_model_for(role)``
    inject models (tests, custom clients); otherwise models come from the config."""
    if cfg.model is None and chat_model_obj is None and chat_model_for is None:
        raise ConfigError("the llm backend needs a model name", where="agents.model",
                          fix="set agents.model, e.g. Qwen/Qwen2.5-VL-7B-Instruct")
    names = {"reasoner": cfg.model or "injected",
             "examiner": cfg.examiner_model or cfg.model or "injected",
             "judge": cfg.judge_model or cfg.model or "injected"}

    def model_for(role: str) -> Any:
        if chat_model_obj is not None:
            return chat_model_obj
        if chat_model_for is not None:
            return chat_model_for(role)
        return chat_model(cfg, names[role])

    prompts = load_prompts(cfg.prompts_dir, cfg.prompts)
    usage = Usage()
    session = session or ModelSession(cfg, usage)
    session.usage = usage

    def role(cls: type, name: str) -> Any:
        return cls(cfg, model_for(name), prompts, usage, session=session, model_name=names[name])

    reasoner: Any = role(LLMReasoner, "reasoner")
    examiner: Any = role(LLMExaminer, "examiner")
    judge: Any = role(LLMJudge, "judge")
    fallbacks = {r: cfg.fallback_for(r) for r in ("reasoner", "examiner", "judge")}
    if "heuristic" in fallbacks.values():
        from worlds_flow.agents.heuristic import make_heuristic_agents

        h = make_heuristic_agents(cfg.model_copy(update={"backend": "heuristic"}))
        if fallbacks["reasoner"] == "heuristic":
            reasoner = FallbackReasoner(reasoner, h.reasoner, "reasoner", session, usage)
        if fallbacks["examiner"] == "heuristic":
            examiner = FallbackExaminer(examiner, h.examiner, "examiner", session, usage)
        if fallbacks["judge"] == "heuristic":
            judge = FallbackJudge(judge, h.judge, "judge", session, usage)
    base = cfg.base_url or cfg.model_provider
    return AgentBackend(
        reasoner=reasoner, examiner=examiner, judge=judge, name="llm", config=cfg,
        model_ids={r: f"{n}@{base}" for r, n in names.items()},
        prompt_hashes={n: f"v{p.version}:{p.sha256[:16]}" for n, p in prompts.items()},
        usage=usage, session=session,
    )


__all__ = ["FallbackExaminer", "FallbackJudge", "FallbackReasoner", "GroundOut", "chat_model",
           "encode_png", "make_llm_agents", "parse_json_reply", "run_tool_loop",
           "set_of_mark_views"]
