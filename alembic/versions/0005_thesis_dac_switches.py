"""the thesis code's double actor-critic: four more switches

``thesis_double_ac`` gains the switches of the departures its actors share with the code's
CATV (``shared_range``, ``off_center_mean``, ``absolute_sigma``, ``unconfined_types``), each
True, which is what every stored ``thesis_double_ac`` trial ran. The stored configurations get
them and their hash is recomputed, so that a sweep submitted again still finds its finished
trials. The hash is written out as it is at this revision (``service.store.specs.config_hash``),
so that a later change there cannot change what this migration does.

Revision ID: 0005
Revises: 0004
Create Date: 2026-12-16 23:45:00
"""

import hashlib
import json
from typing import Any

import sqlalchemy as sa

from alembic import op

revision = "0005"
down_revision = "0004"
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
    sa.column("results_version", sa.Integer),
)
ALGORITHM = "thesis_double_ac"
NEW = ("shared_range", "off_center_mean", "absolute_sigma", "unconfined_types")


def _hash(row: Any, params: dict[str, Any]) -> str:
    fields = {"env": row.env, "algorithm": row.algorithm, "params": params, "steps": row.steps,
              "curve_points": row.curve_points, "results_version": row.results_version}
    return hashlib.sha256(json.dumps(fields, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def _rehash(new_params: Any) -> None:
    conn = op.get_bind()
    rows = conn.execute(sa.select(config).where(config.c.algorithm == ALGORITHM)).all()
    # two passes, so that no intermediate state repeats a hash (the column is unique)
    for row in rows:
        conn.execute(config.update().where(config.c.id == row.id).values(hash=f"migrating-{row.id}"))
    for row in rows:
        params = new_params(row.params)
        conn.execute(config.update().where(config.c.id == row.id).values(params=params, hash=_hash(row, params)))


def upgrade() -> None:
    _rehash(lambda params: dict(sorted({**params, **{name: True for name in NEW}}.items())))


def downgrade() -> None:
    conn = op.get_bind()
    rows = conn.execute(sa.select(config).where(config.c.algorithm == ALGORITHM)).all()
    other = sum(1 for row in rows if not all(row.params.get(name, True) for name in NEW))
    if other:
        raise RuntimeError(f"cannot downgrade: {other} thesis_double_ac configurations with one of {NEW} off have "
                           "no place in revision 0004")
    _rehash(lambda params: {k: v for k, v in params.items() if k not in NEW})
