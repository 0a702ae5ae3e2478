"""results version in the configuration hash; CATV's greedy_type

A configuration's hash now covers the version of core's results
(``core.RESULTS_VERSION``), and CATV has a new parameter, ``greedy_type``, whose
default ("argmax") is what every stored CATV trial ran.  The stored configurations
get both and their hash is recomputed, so that a sweep submitted again still finds
its finished trials.  The hash is written out here as it was at this revision
(``service.store.specs.config_hash``), so that a later change there cannot change what
this migration does.

Revision ID: 0002
Revises: 0001
Create Date: 2026-12-15 02:00:00
"""

import hashlib
import json
from typing import Any

import sqlalchemy as sa

from alembic import op

revision = "0002"
down_revision = "0001"
branch_labels = None
depends_on = None

config = sa.table(
    "config",
    sa.column("id", sa.Integer),
    sa.column("hash", sa.String),
    sa.column("env", sa.String),
    sa.column("algorithm", sa.String),
    sa.column("params", sa.JSON),
    sa.column("steps", sa.Integer),
    sa.column("curve_points", sa.Integer),
)


def _hash(row: Any, params: dict[str, Any], version: int | None) -> str:
    fields = {"env": row.env, "algorithm": row.algorithm, "params": params, "steps": row.steps,
              "curve_points": row.curve_points}
    if version is not None:
        fields["results_version"] = version
    canonical = json.dumps(fields, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(canonical.encode()).hexdigest()


def _rehash(new_params: Any, version: int | None) -> None:
    conn = op.get_bind()
    rows = conn.execute(sa.select(config)).all()
    # two passes, so that no intermediate state repeats a hash (the column is unique)
    for row in rows:
        conn.execute(config.update().where(config.c.id == row.id).values(hash=f"migrating-{row.id}"))
    for row in rows:
        params = new_params(row)
        conn.execute(config.update().where(config.c.id == row.id)
                     .values(params=params, hash=_hash(row, params, version)))


def _with_greedy_type(row: Any) -> dict[str, Any]:
    if row.algorithm != "catv":
        return row.params
    return dict(sorted({**row.params, "greedy_type": "argmax"}.items()))


def _without_greedy_type(row: Any) -> dict[str, Any]:
    return {k: v for k, v in row.params.items() if k != "greedy_type"}


def upgrade() -> None:
    op.add_column("config", sa.Column("results_version", sa.Integer(), server_default="1", nullable=False))
    _rehash(_with_greedy_type, 1)


def downgrade() -> None:
    conn = op.get_bind()
    later = conn.execute(sa.text("SELECT count(*) FROM config WHERE results_version <> 1")).scalar()
    first = sum(1 for row in conn.execute(sa.select(config)).all()
                if row.params.get("greedy_type", "argmax") != "argmax")
    if later or first:
        raise RuntimeError(f"cannot downgrade: {later} configurations of a later results version and "
                           f"{first} with greedy_type other than 'argmax' have no place in revision 0001")
    _rehash(_without_greedy_type, None)
    op.drop_column("config", "results_version")
