"""Run the Alembic migrations from code (the service upgrades to head on start).

The migration scripts are the top-level ``alembic/`` folder of a checkout; an installed
wheel carries them as ``service/store/migrations`` (pyproject.toml's package data), beside
this module.
"""

from pathlib import Path

import sqlalchemy as sa
from alembic.config import Config
from alembic.script import ScriptDirectory

from alembic import command

HERE = Path(__file__).resolve().parent


def migrations_folder() -> Path:
    installed = HERE / "migrations"
    return installed if installed.is_dir() else HERE.parents[1] / "alembic"


def alembic_config(url: str) -> Config:
    cfg = Config()
    cfg.set_main_option("script_location", str(migrations_folder()))
    cfg.attributes["url"] = url
    cfg.attributes["configure_logger"] = False
    return cfg


def head() -> str:
    """The newest revision of the migrations."""
    return str(ScriptDirectory.from_config(alembic_config("")).get_current_head())


def revision_of(engine: sa.Engine) -> str | None:
    """The revision a database is at (none: never migrated)."""
    with engine.connect() as conn:
        if not sa.inspect(conn).has_table("alembic_version"):
            return None
        return conn.execute(sa.text("SELECT version_num FROM alembic_version")).scalar()


def upgrade(url: str, revision: str = "head") -> None:
    command.upgrade(alembic_config(url), revision)


def downgrade(url: str, revision: str = "base") -> None:
    command.downgrade(alembic_config(url), revision)
