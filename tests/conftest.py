"""Shared fixtures: a results database on SQLite and on the real PostgreSQL server."""

import os
from collections.abc import Iterator

import psycopg
import pytest
import ray
from sqlalchemy import text

from service.store.engine import make_engine, make_sessionmaker
from service.store.migrate import upgrade
from tests.alone import turn
from tests.support import TABLES
from worker.dispatcher import start_ray

PG_SERVER = os.environ.get("MLSWEEP_TEST_PG", "postgresql://postgres@127.0.0.1:5432")
PG_DB = f"mlsweep_test_{os.getpid()}"  # a database of this test run's own


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item, nextitem):
    with turn(alone=item.get_closest_marker("alone") is not None):
        yield


def pg_url(name: str = PG_DB) -> str:
    return f"{PG_SERVER}/{name}"


def create_pg_database(name: str) -> str:
    """A new, empty database on the real server, migrated to head."""
    with psycopg.connect(f"{PG_SERVER}/postgres", autocommit=True) as conn:
        conn.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')
        conn.execute(f'CREATE DATABASE "{name}"')
    upgrade(pg_url(name))
    return pg_url(name)


def drop_pg_database(name: str) -> None:
    with psycopg.connect(f"{PG_SERVER}/postgres", autocommit=True) as conn:
        conn.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')


@pytest.fixture(scope="session")
def pg_database() -> Iterator[str]:
    """This test run's database on the real server (two runs never share one)."""
    url = create_pg_database(PG_DB)
    yield url
    drop_pg_database(PG_DB)


@pytest.fixture(params=["sqlite", pytest.param("postgres", marks=pytest.mark.postgres)])
def db_url(request, tmp_path) -> str:
    """An empty, migrated database: a new SQLite file, or the PostgreSQL test database truncated."""
    if request.param == "sqlite":
        url = f"sqlite:///{tmp_path / 'test.db'}"
        upgrade(url)
        return url
    url = request.getfixturevalue("pg_database")
    engine = make_engine(url)
    with engine.begin() as conn:
        conn.execute(text(f"TRUNCATE {TABLES} RESTART IDENTITY CASCADE"))
    engine.dispose()
    return url


@pytest.fixture(params=["sqlite", pytest.param("postgres", marks=pytest.mark.postgres)])
def own_db_url(request, tmp_path) -> Iterator[str]:
    """A database of this test's own, migrated to head: for a test that downgrades it."""
    if request.param == "sqlite":
        url = f"sqlite:///{tmp_path / 'own.db'}"
        upgrade(url)
        yield url
        return
    name = f"{PG_DB}_{request.node.name.split('[')[0][-30:]}".lower()
    yield create_pg_database(name)
    drop_pg_database(name)


@pytest.fixture
def engine(db_url):
    engine = make_engine(db_url)
    yield engine
    engine.dispose()


@pytest.fixture
def sessions(engine):
    return make_sessionmaker(engine)


@pytest.fixture(scope="session")
def local_ray():
    """A real local Ray for this test session (two CPUs, as the machine has)."""
    start_ray(None, num_cpus=2)
    yield
    ray.shutdown()
