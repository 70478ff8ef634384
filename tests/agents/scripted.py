"""A scripted LangChain chat model for tool-loop tests (GenericFakeChatModel cannot bind tools)."""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import Any

from langchain_core.language_models.chat_models import BaseChatModel
from langchain_core.messages import AIMessage, BaseMessage
from langchain_core.outputs import ChatGeneration, ChatResult

Step = AIMessage | str | Callable[[list[BaseMessage]], AIMessage | str]


def call(name: str, args: dict[str, Any], i: int = 0) -> AIMessage:
    return AIMessage(content="", tool_calls=[{"name": name, "args": args, "id": f"c{i}",
                                              "type": "tool_call"}])


def final(obj: Any) -> AIMessage:
    return AIMessage(content=obj if isinstance(obj, str) else json.dumps(obj),
                     usage_metadata={"input_tokens": 100, "output_tokens": 20,
                                     "total_tokens": 120})


class ScriptedChatModel(BaseChatModel):
    """Replies with the next scripted step; records every request's messages and bound tools."""

    steps: list[Any]
    seen: list[list[BaseMessage]] = []
    bound_tools: list[list[str]] = []

    @property
    def _llm_type(self) -> str:
        return "scripted"

    def bind_tools(self, tools, **kwargs):  # type: ignore[override]
        self.bound_tools.append([getattr(t, "name", str(t)) for t in tools])
        return self

    def _generate(self, messages, stop=None, run_manager=None, **kwargs) -> ChatResult:
        self.seen.append(list(messages))
        if not self.steps:
            raise AssertionError("script exhausted")
        step = self.steps.pop(0)
        if callable(step) and not isinstance(step, AIMessage):
            step = step(list(messages))
        msg = step if isinstance(step, AIMessage) else AIMessage(content=str(step))
        return ChatResult(generations=[ChatGeneration(message=msg)])
