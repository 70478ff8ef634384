"""One error family for every entry point.

Each error says *what* went wrong, *where* (file, YAML path, argument, object id) and *how to fix
it*, so the CLI can print it without a traceback and an agent can be handed it as a tool result.
"""

from __future__ import annotations


class WorldsError(Exception):
    """Base class: a user-facing error with what / where / fix."""

    exit_code = 2

    def __init__(self, what: str, *, where: str | None = None, fix: str | None = None) -> None:
        self.what = what
        self.where = where
        self.fix = fix
        super().__init__(self.message)

    @property
    def message(self) -> str:
        parts = [self.what if self.where is None else f"{self.where}: {self.what}"]
        if self.fix:
            parts.append(f"fix: {self.fix}")
        return "\n".join(parts)


class MapError(WorldsError):
    """A map file is missing, unreadable, corrupt, or yields nothing in the area of interest."""


class ConfigError(WorldsError):
    """A YAML config or CLI setting is malformed (unknown key, wrong type, bad value)."""


class QueryError(WorldsError):
    """A Find/Inspect query names an unknown class, relation or filter."""


class UnknownIdError(QueryError):
    """An object id that is not in the SWS (never stored; returned to the caller)."""

    def __init__(self, object_id: str, close_matches: list[str] | None = None) -> None:
        self.object_id = object_id
        self.close_matches = list(close_matches or [])
        fix = (
            f"did you mean: {', '.join(self.close_matches)}?"
            if self.close_matches
            else "use find() to list valid ids"
        )
        super().__init__(f"unknown object id {object_id!r}", where="SWS", fix=fix)


class PlanningError(WorldsError):
    """A tour cannot be planned from the given requests or contract."""


class SensingError(WorldsError):
    """An observation, image or segmentation input is invalid."""


class AgentError(WorldsError):
    """An agent backend returned something invalid (bad JSON, unknown id, wrong schema)."""


class StorageError(WorldsError):
    """A run folder or checkpoint database cannot be read or written (corrupt, read-only, full)."""

class ServiceError(WorldsError):
    """A peer service (the model server) is unreachable or refuses requests after bounded retries:
    the run stops with its checkpoints intact (``worlds resume`` once the service is back)."""


class ContextOverflowError(AgentError):
    """A prompt longer than the model server's context window (sizes named in the message)."""


class LinkError(WorldsError):
    """A MAVLink link was lost or a vehicle did not acknowledge a command."""


class FlightError(WorldsError):
    """A vehicle refused a command, or a safety rule (geofence, battery, leg timeout) stopped
    the flight; the message names the command and the vehicle's own answer."""
