"""The tool loop of every llm role, in two tool-calling modes behind the same caps and validation.

- ``native``: OpenAI tool calls (``bind_tools``; vLLM, SGLang, llama.cpp with a tool template).
- ``json``: each turn the model returns ONE JSON object: ``{"tool": NAME, "args": {...}}`` from the
  union of the tools' argument schemas, or ``{"tool": "final", "args": ANSWER}``. With
  ``response_format: json_schema`` the server enforces that union with a grammar; with ``none``
  the reply is parsed and validated and an invalid one is repaired (bounded), like a final answer.

A turn is one model request. After ``max_turns`` tool turns the model is asked once more, without
tools, for its answer. A final answer is validated by pydantic, then pruned: each item citing an
unknown id is dropped and named in the repair message with close valid ids and the id namespaces
that exist now. After ``max_invalid`` repairs the pruned answer is kept (graceful degradation,
recorded as ``salvaged`` in the trace) unless it is unusable (``essential``), then AgentError.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

from pydantic import BaseModel, ValidationError

from worlds_flow.agents.base import AgentsConfig, Usage
from worlds_flow.agents.llm_transport import ModelSession
from worlds_flow.errors import AgentError, WorldsError
from worlds_flow.tools.sws import dispatch

T = TypeVar("T", bound=BaseModel)
Prune = Callable[[T], tuple[T, list[str]]]
FINAL = "final"
_FENCE = re.compile(r"```(?:json)?\s*(.*?)```", re.S)


def parse_json_reply(text: str) -> Any:
    """The JSON object of a reply: the whole text, a ```json fence, or the outermost {...}."""
    t = text.strip()
    m = _FENCE.search(t)
    if m:
        t = m.group(1).strip()
    try:
        return json.loads(t)
    except json.JSONDecodeError:
        i, j = t.find("{"), t.rfind("}")
        if i >= 0 and j > i:
            return json.loads(t[i:j + 1])
        raise


def content_text(content: Any) -> str:
    if isinstance(content, str):
        return content
    if isinstance(content, list):
        return "".join(b.get("text", "") if isinstance(b, dict) else str(b) for b in content)
    return str(content)


# --------------------------------------------------------------------------------------------
# JSON-mode schemas
# --------------------------------------------------------------------------------------------
MAX_ITEMS = 3  # grammar bounds: a small model under a grammar can otherwise list or babble
MAX_CHARS = 48  # until max_tokens cuts the JSON (pydantic still validates the reply's values)
_STR = {"type": "string", "maxLength": 60}
# The attribute keys the grammar gives a model: those the interpret prompt names, which include
# every key grounding checks against the map (storeys as building:levels, a street number as
# addr:housenumber); a key the grammar leaves out is one a model under it can never say.
ATTRIBUTE_KEYS = {k: _STR for k in ("colour", "roof_colour", "wall_colour", "roof_shape",
                                    "vehicle_type", "size", "levels", "area", "area_against",
                                    "access", "surface", "region", "address",
                                    "address_street", "height")}
EVIDENCE_KEYS = {"object_id": _STR, "note": _STR, "weight": {"type": "number"}}
# Id fields: in json mode the grammar allows only ids that appeared in the conversation (the
# prompt and the tool results), the rule "cite only ids from a tool result" made structural.
ID_FIELDS = frozenset({"object_id", "target_id", "other_object_id"})
ID_RE = re.compile(r"\b(?:osm:(?:way|node|relation)/\d+|rt:\d+)\b")
REQUEST_RE = re.compile(r"\br\d+:q\d+\b")


def constrain_ids(schema: Any, ids: Sequence[str], request_ids: Sequence[str]) -> Any:
    """Replace free id strings (ID_FIELDS, arrays of id strings, request_id) by enums."""

    def id_enum(node: Any, allowed: Sequence[str]) -> Any:
        if not allowed:
            return node
        if isinstance(node, dict) and node.get("type") == "string":
            return {"enum": list(allowed)}
        if isinstance(node, dict) and "anyOf" in node:
            return {**node, "anyOf": [id_enum(o, allowed) for o in node["anyOf"]]}
        return node

    def walk(node: Any, key: str | None = None) -> Any:
        if isinstance(node, list):
            return [walk(v, key) for v in node]
        if not isinstance(node, dict):
            return node
        if key in ID_FIELDS:
            return id_enum(node, ids)
        if key == "request_id":
            return id_enum(node, request_ids)
        if node.get("type") == "array" and isinstance(node.get("items"), dict) and (
                node["items"].get("type") == "string") and key and key.endswith(
                ("ids", "anchors", "ranking")):
            return {**node, "items": id_enum(node["items"], ids)}
        if request_ids and node.get("type") == "array" and "request_id" in (
                node.get("items") or {}).get("properties", {}):
            # one verdict per question asked
            node = {**node, "maxItems": min(node.get("maxItems", MAX_ITEMS), len(request_ids))}
        out = {}
        for k, v in node.items():
            if k == "properties" and isinstance(v, dict):
                out[k] = {pk: walk(pv, pk) for pk, pv in v.items()}
            else:
                out[k] = walk(v, key if k in ("anyOf", "items") else None)
        return out

    return walk(schema)


def inline_schema(model: type[BaseModel], *, bounded: bool = False) -> dict[str, Any]:
    """The model's JSON schema with $refs inlined and titles dropped (a grammar-friendly shape);
    ``bounded`` caps arrays and free strings for the grammar."""
    raw = model.model_json_schema()
    defs = raw.pop("$defs", {})

    def walk(node: Any) -> Any:
        if isinstance(node, dict):
            ref = node.get("$ref")
            if isinstance(ref, str) and ref.startswith("#/$defs/"):
                return walk(defs[ref.rsplit("/", 1)[1]])
            out = {k: walk(v) for k, v in node.items() if k not in ("title", "description")}
            if bounded and out.get("type") == "array":
                out.setdefault("maxItems", MAX_ITEMS)
            if bounded and out.get("type") == "string" and "enum" not in out:
                out.setdefault("maxLength", MAX_CHARS)
            if bounded and out.get("type") == "object" and "properties" not in out:
                # Free-form maps: grammars do not bound their keys (maxProperties is ignored), so
                # give them the keys the prompts name.
                val = out.get("additionalProperties")
                keys = (ATTRIBUTE_KEYS if isinstance(val, dict) and val.get("type") == "string"
                        else EVIDENCE_KEYS)
                out = {"type": "object", "properties": dict(keys), "additionalProperties": False}
            return out
        if isinstance(node, list):
            return [walk(v) for v in node]
        return node

    return walk(raw)


def _envelope(name: str, args: dict[str, Any]) -> dict[str, Any]:
    return {"type": "object", "properties": {"tool": {"const": name}, "args": args},
            "required": ["tool", "args"], "additionalProperties": False}


def turn_schema(tools: Sequence[Any], final: type[BaseModel], *, final_only: bool,
                ids: Sequence[str] = (), request_ids: Sequence[str] = ()) -> dict:
    """One turn's reply: a tool call from the union of tool schemas, or the final answer; ids
    limited to ``ids`` (those seen so far) when given."""
    if ids or request_ids:
        return constrain_ids(turn_schema(tools, final, final_only=final_only), ids, request_ids)
    if not tools:
        return inline_schema(final, bounded=True)
    options = [] if final_only else [_envelope(t.name, inline_schema(t.args_schema, bounded=True))
                                     for t in tools]
    options.append(_envelope(FINAL, inline_schema(final, bounded=True)))
    return options[0] if len(options) == 1 else {"anyOf": options}


def llguidance_grammar(schema: dict[str, Any]) -> str:
    """llama.cpp's ``grammar`` field for `schema` as llguidance JSON with no whitespace: the same
    constraint as response_format json_schema at about a third of the tokens for pretty JSON."""
    compact = {**schema, "x-guidance": {"whitespace_flexible": False, "item_separator": ",",
                                        "key_separator": ":", "whitespace_pattern": ""}}
    return "%llguidance {}\nstart: %json " + json.dumps(compact)


def _signature(tool: Any) -> str:
    props = inline_schema(tool.args_schema).get("properties", {})
    return f"{tool.name}({', '.join(props)}): {(tool.description or '').strip().splitlines()[0]}"


def json_protocol(tools: Sequence[Any], max_turns: int) -> str:
    """The static protocol text of json mode (first in the prompt, so the prefix cache holds it)."""
    if not tools:
        return "Reply with exactly one JSON object and nothing else."
    lines = "\n".join(f"- {_signature(t)}" for t in tools)
    return ("Each reply is exactly one JSON object and nothing else. To call a tool reply "
            '{"tool": NAME, "args": {...}}; its result comes back in the next message. Tools:\n'
            f"{lines}\nWhen you are done reply {{\"tool\": \"final\", \"args\": ANSWER}} where "
            f"ANSWER is the JSON object your instructions describe. At most {max_turns} tool "
            "turns.")


# --------------------------------------------------------------------------------------------
# The loop
# --------------------------------------------------------------------------------------------
def _cut(text: str, limit: int | None) -> str:
    if limit is None or len(text) <= limit:
        return text
    return text[:limit] + f" ... [cut at {limit} of {len(text)} characters]"


def _schema_error(e: ValidationError) -> str:
    return "your reply does not match the schema: " + "; ".join(
        f"{'.'.join(str(p) for p in err['loc'])}: {err['msg']}" for err in e.errors()[:8])


def run_tool_loop(
    model: Any,
    messages: list[Any],
    *,
    tools: Sequence[Any],
    schema: type[T],
    max_turns: int,
    max_invalid: int,
    role: str,
    usage: Usage,
    check: Callable[[T], None] | None = None,
    prune: Prune | None = None,
    essential: Callable[[T], str | None] | None = None,
    bind: dict[str, Any] | None = None,
    stage: str | None = None,
    mode: str = "native",
    response_format: str = "json_schema",
    session: ModelSession | None = None,
    model_name: str = "",
    agent: str | None = None,
    valid_id: Callable[[str], bool] | None = None,
    tool_result_chars: int | None = None,
) -> T:
    """Drive one role until a final reply that passes `schema`, `prune`, `check`, `essential`.

    ``prune(obj) -> (obj without invalid items, one message per dropped item)``; ``check`` raises
    for problems that cannot be dropped; ``essential(obj)`` names why a pruned answer is unusable.
    Tool errors go back to the model as tool results. Raises AgentError when no usable answer
    comes within the caps."""
    from langchain_core.messages import AIMessage, HumanMessage, SystemMessage, ToolMessage

    session = session or ModelSession(AgentsConfig(), usage)
    stage = stage or role
    params = dict(bind or {})
    if mode == "json":
        messages.insert(0, SystemMessage(json_protocol(tools, max_turns)))
    native = model.bind_tools(list(tools)) if (tools and mode == "native") else model

    def runner_for(final_only: bool) -> tuple[Any, dict[str, Any]]:
        base = model if final_only else native
        p = dict(params)
        if mode == "json" and response_format in ("json_schema", "llguidance"):
            ids: list[str] = []
            reqs: list[str] = []
            if valid_id is not None:
                text = " ".join(content_text(m.content) for m in messages)
                ids = [i for i in dict.fromkeys(ID_RE.findall(text)) if valid_id(i)]
                reqs = list(dict.fromkeys(REQUEST_RE.findall(text)))
            # In the request body as-is (extra_body): LangChain's own response_format handling
            # would switch to its parse API, which raises on a reply cut by max_tokens.
            turn = turn_schema(tools, schema, final_only=final_only, ids=ids, request_ids=reqs)
            if response_format == "llguidance":
                p["extra_body"] = {"grammar": llguidance_grammar(turn)}
            else:
                p["extra_body"] = {"response_format": {"type": "json_schema", "json_schema": {
                    "name": f"{stage}_turn", "schema": turn}}}
        return (base.bind(**p) if p else base), p

    invalid = turns = 0
    final_only = False
    last: T | None = None
    problems: list[str] = []
    while True:
        runner, p = runner_for(final_only)
        ai = session.invoke(runner, messages, role=role, stage=stage, mode=mode,
                            model_name=model_name, params=p, agent=agent)
        turns += 1
        error: str | None = None
        answer: Any = None
        calls: list[dict[str, Any]] = []
        if mode == "native":
            messages.append(ai)
            calls = [{"name": c["name"], "args": dict(c.get("args") or {}), "id": c.get("id")}
                     for c in (getattr(ai, "tool_calls", None) or [])]
            if not calls:
                try:
                    answer = parse_json_reply(content_text(ai.content))
                except json.JSONDecodeError as e:
                    error = f"your reply is not valid JSON ({e.msg} at char {e.pos})"
        else:
            text = content_text(ai.content)
            messages.append(AIMessage(content=text))
            try:
                obj = parse_json_reply(text)
                if tools:
                    if not isinstance(obj, dict) or "tool" not in obj:
                        raise ValueError('reply {"tool": NAME, "args": {...}}')
                    if obj["tool"] == FINAL:
                        answer = obj.get("args")
                    else:
                        calls = [{"name": str(obj["tool"]), "args": dict(obj.get("args") or {}),
                                  "id": None}]
                        usage.add(role, stage=stage, tool_calls=1)
                else:
                    answer = obj
            except json.JSONDecodeError as e:
                error = f"your reply is not valid JSON ({e.msg} at char {e.pos})"
            except (ValueError, TypeError) as e:
                error = f"your reply is not a tool call or final answer: {e}"
        if calls and not final_only:
            results = [(c, _cut(dispatch(tools, c["name"], c["args"]), tool_result_chars))
                       for c in calls]
            if mode == "native":
                messages.extend(ToolMessage(content=out, tool_call_id=c["id"] or c["name"])
                                for c, out in results)
            else:
                c, out = results[0]
                messages.append(HumanMessage(f"result of {c['name']}: {out}"))
            if turns >= max_turns:
                final_only = True
                messages.append(HumanMessage(
                    f"Turn cap reached ({max_turns} turns). Reply now with your final JSON "
                    "object only; no more tool calls."))
            continue
        if calls:
            error = "tool calls are no longer allowed (turn cap reached)"
        if error is None:
            fatal: str | None = None
            try:
                obj = schema.model_validate(answer)
                problems = []
                if prune is not None:
                    obj, problems = prune(obj)
                last = obj
                if check is not None:
                    check(obj)
                fatal = essential(obj) if essential is not None else None
            except ValidationError as e:
                fatal = _schema_error(e)
            except WorldsError as e:
                fatal = e.message
            if not problems and fatal is None:
                return obj
            error = "\n".join([*problems, *([fatal] if fatal else [])])
            if fatal is None and invalid >= max_invalid and last is not None:
                # Graceful degradation: keep the valid parts, report each dropped item.
                usage.add(role, stage=stage, dropped_items=len(problems))
                if session.trace is not None:
                    session.trace("salvaged", role=role, stage=stage, agent=agent,
                                  dropped=problems)
                return last
        invalid += 1
        usage.add(role, stage=stage, invalid_replies=1)
        if invalid > max_invalid:
            raise AgentError(f"no valid reply after {invalid} attempts: {error}", where=role,
                             fix="check the model/prompt; the last error was sent to the model")
        messages.append(HumanMessage(f"error: {error}\nReply again with the corrected JSON "
                                     "object only."))


__all__ = ["FINAL", "content_text", "inline_schema", "json_protocol", "llguidance_grammar",
           "parse_json_reply",
           "run_tool_loop", "turn_schema"]
