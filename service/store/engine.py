"""Engines and sessions: SQLite in WAL mode with a busy timeout and foreign keys, or
PostgreSQL through psycopg 3 with a pool and pre-ping (a restarted server is survived).

Reads and writes are told apart (``Store``): on SQLite a write takes the one write lock
at its start (``BEGIN IMMEDIATE``) while a read takes none (``BEGIN``), so readers never
wait for each other nor for the writer (WAL); on PostgreSQL a read is a read-only
transaction, so a read that tried to write would fail loudly.
"""

from collections.abc import Iterator
from contextlib import AbstractContextManager, contextmanager
from dataclasses import dataclass
from typing import Any

from sqlalchemy import Connection, Engine, Select, create_engine, event
from sqlalchemy import exc as db_errors
from sqlalchemy.engine import make_url
from sqlalchemy.orm import Session, sessionmaker

SQLITE_BUSY_SECONDS = 30.0
PG_CONNECT_TIMEOUT = 5  # seconds: a server that does not answer is a clear error, not a hang
POOL_TIMEOUT = 10.0  # seconds a request waits for a free connection before it is a 503

# what a database that cannot answer now raises (down, restarting, locked, out of connections)
DATABASE_ERRORS = (db_errors.OperationalError, db_errors.InterfaceError, db_errors.TimeoutError,
                   db_errors.DisconnectionError)


def normalize_url(url: str) -> str:
    """PostgreSQL URLs go through psycopg 3 whatever driver they name."""
    u = make_url(url)
    if u.get_backend_name() == "postgresql":
        u = u.set(drivername="postgresql+psycopg")
    return u.render_as_string(hide_password=False)


def is_sqlite(url: str) -> bool:
    return make_url(url).get_backend_name() == "sqlite"


def make_engine(url: str, pool_size: int = 5, busy_seconds: float = SQLITE_BUSY_SECONDS) -> Engine:
    """An engine; ``busy_seconds``: how long an SQLite write waits for another writer."""
    url = normalize_url(url)
    if is_sqlite(url):
        engine = create_engine(url, pool_size=pool_size, max_overflow=pool_size, pool_timeout=POOL_TIMEOUT,
                               connect_args={"timeout": busy_seconds, "check_same_thread": False})

        @event.listens_for(engine, "connect")
        def _sqlite_pragmas(dbapi_connection: Any, _record: Any) -> None:
            # pysqlite's own transaction handling would defer BEGIN; we issue it ourselves
            dbapi_connection.isolation_level = None
            cursor = dbapi_connection.cursor()
            cursor.execute("PRAGMA journal_mode=WAL")
            cursor.execute(f"PRAGMA busy_timeout={int(busy_seconds * 1000)}")
            cursor.execute("PRAGMA foreign_keys=ON")
            cursor.execute("PRAGMA synchronous=NORMAL")
            cursor.close()

        @event.listens_for(engine, "begin")
        def _sqlite_begin(conn: Connection) -> None:
            # a write takes the write lock at once: SQLite has one writer, and a transaction
            # that read first and wrote later would fail with "database is locked"
            read_only = conn.get_execution_options().get("read_only", False)
            conn.exec_driver_sql("BEGIN" if read_only else "BEGIN IMMEDIATE")

        return engine
    return create_engine(url, pool_pre_ping=True, pool_size=pool_size, max_overflow=pool_size,
                         pool_timeout=POOL_TIMEOUT, connect_args={"connect_timeout": PG_CONNECT_TIMEOUT})


def make_sessionmaker(engine: Engine, read_only: bool = False) -> sessionmaker[Session]:
    if read_only:
        options = {"read_only": True}
        if engine.dialect.name == "postgresql":
            options["postgresql_readonly"] = True
        engine = engine.execution_options(**options)
    return sessionmaker(engine, expire_on_commit=False)


@contextmanager
def session_scope(factory: sessionmaker[Session]) -> Iterator[Session]:
    """A session whose transaction commits on success and rolls back on error."""
    with factory() as session, session.begin():
        yield session


def driver_rows(session: Session, query: Select[Any]) -> list[tuple[Any, ...]]:
    """A query's rows as the database driver returns them, plain tuples: for a million rows
    SQLAlchemy's Row objects and type processing cost three times the query itself. Only for
    queries whose values need no conversion (numbers; strings given as plain ``str``)."""
    connection = session.connection()
    compiled = query.compile(dialect=connection.dialect, compile_kwargs={"render_postcompile": True})  # IN lists
    params: Any = compiled.construct_params()
    if compiled.positional:
        params = tuple(params[name] for name in compiled.positiontup or ())
    cursor = connection.connection.dbapi_connection.cursor()  # type: ignore[union-attr]
    try:
        cursor.execute(str(compiled), params)
        return list(cursor.fetchall())
    finally:
        cursor.close()


@dataclass
class Store:
    """A database's engine with its two kinds of session."""

    engine: Engine
    reads: sessionmaker[Session]
    writes: sessionmaker[Session]

    @classmethod
    def open(cls, url: str, pool_size: int = 5, busy_seconds: float = SQLITE_BUSY_SECONDS) -> "Store":
        engine = make_engine(url, pool_size, busy_seconds)
        return cls(engine, make_sessionmaker(engine, read_only=True), make_sessionmaker(engine))

    def read(self) -> AbstractContextManager[Session]:
        """A read-only transaction (rolled back at the end)."""
        return session_scope(self.reads)

    def write(self) -> AbstractContextManager[Session]:
        """A transaction that commits at the end, or rolls back on an error."""
        return session_scope(self.writes)

    def close(self) -> None:
        self.engine.dispose()
