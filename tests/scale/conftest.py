"""One real PostgreSQL server per test session (skipped with the reason when it cannot start)."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from tests.scale.pg_server import PgServer, start_server, unavailable_reason


@pytest.fixture(scope="session")
def pg_server() -> Iterator[PgServer]:
    why = unavailable_reason()
    if why:
        pytest.skip(why)
    server = start_server()
    try:
        yield server
    finally:
        server.stop()


@pytest.fixture(scope="module")
def pg_dsn(pg_server: PgServer, request: pytest.FixtureRequest) -> str:
    """A fresh database per test module on the shared server."""
    name = "t_" + request.module.__name__.rsplit(".", 1)[-1].lower()
    return pg_server.create_database(name)
