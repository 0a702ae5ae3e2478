"""Shared fixtures: a results database on SQLite and on the real PostgreSQL server."""

import os

import psycopg
import pytest
import ray
from sqlalchemy import text

from service.db.engine import make_engine, make_sessionmaker
from service.db.migrate import upgrade
from worker.dispatcher import start_ray

PG_SERVER = os.environ.get("MLSWEEP_TEST_PG", "postgresql://postgres@127.0.0.1:5432")
PG_DB = "mlsweep_test"


def pg_url() -> str:
    return f"{PG_SERVER}/{PG_DB}"


@pytest.fixture(scope="session")
def pg_database() -> str:
    """A database of our own on the real server, created once and migrated to head."""
    with psycopg.connect(f"{PG_SERVER}/postgres", autocommit=True) as conn:
        if not conn.execute("SELECT 1 FROM pg_database WHERE datname = %s", (PG_DB,)).fetchone():
            conn.execute(f'CREATE DATABASE "{PG_DB}"')
    engine = make_engine(pg_url())
    with engine.begin() as conn:  # start from nothing, whatever an earlier run left
        conn.execute(text("DROP SCHEMA public CASCADE"))
        conn.execute(text("CREATE SCHEMA public"))
    engine.dispose()
    upgrade(pg_url())
    return pg_url()


TABLES = "sweep_trial, sweep_config, trial, sweep, config"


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
