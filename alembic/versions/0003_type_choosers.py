"""the two type choosers: CATV's type_target, double_ac's shared_critic

Two new parameters whose defaults ("greedy", false) are what every stored CATV and
double_ac trial ran.  The stored configurations get them and their hash is recomputed,
so that a sweep submitted again still finds its finished trials.  The hash is written
out as it is at this revision (``service.store.specs.config_hash``), so that a later
change there cannot change what this migration does.

Revision ID: 0003
Revises: 0002
Create Date: 2026-12-16 07:00:00
"""

import hashlib
import json
from typing import Any

import sqlalchemy as sa

from alembic import op

revision = "0003"
down_revision = "0002"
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
NEW = {"catv": ("type_target", "greedy"), "double_ac": ("shared_critic", False)}


def _hash(row: Any, params: dict[str, Any]) -> str:
    fields = {"env": row.env, "algorithm": row.algorithm, "params": params, "steps": row.steps,
              "curve_points": row.curve_points, "results_version": row.results_version}
    canonical = json.dumps(fields, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(canonical.encode()).hexdigest()


def _rehash(new_params: Any) -> None:
    conn = op.get_bind()
    rows = conn.execute(sa.select(config)).all()
    # two passes, so that no intermediate state repeats a hash (the column is unique)
    for row in rows:
        conn.execute(config.update().where(config.c.id == row.id).values(hash=f"migrating-{row.id}"))
    for row in rows:
        params = new_params(row)
        conn.execute(config.update().where(config.c.id == row.id).values(params=params, hash=_hash(row, params)))


def _with_choosers(row: Any) -> dict[str, Any]:
    if row.algorithm not in NEW:
        return row.params
    name, default = NEW[row.algorithm]
    return dict(sorted({**row.params, name: default}.items()))


def _without_choosers(row: Any) -> dict[str, Any]:
    return {k: v for k, v in row.params.items() if k not in ("type_target", "shared_critic")}


def upgrade() -> None:
    _rehash(_with_choosers)


def downgrade() -> None:
    conn = op.get_bind()
    other = sum(1 for row in conn.execute(sa.select(config)).all() if row.algorithm in NEW
                and row.params.get(NEW[row.algorithm][0], NEW[row.algorithm][1]) != NEW[row.algorithm][1])
    new_envs = conn.execute(
        sa.text("SELECT count(*) FROM config WHERE env NOT IN ('cartpole', 'mountaincar')")).scalar()
    if other or new_envs:
        raise RuntimeError(f"cannot downgrade: {other} configurations with a type chooser other than the thesis' "
                           f"and {new_envs} of environments added since have no place in revision 0002")
    _rehash(_without_choosers)
