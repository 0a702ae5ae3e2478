"""the queue at a million trials: no foreign keys on trials and memberships; an index of the pending

PostgreSQL checks a foreign key row by row, with a lock on the referenced row: a sweep of a
million trials spent 11 of its enqueue's 26 seconds checking ``trial.config_id``,
``sweep_trial.trial_id`` and ``sweep_trial.sweep_id`` (one machine, measured statement by
statement). Nothing here can break them: every such row is written by ``enqueue_sweep`` in the
transaction that writes (or finds) its configuration, trial and sweep, and nothing deletes a
sweep, a configuration or a trial. ``sweep_config`` keeps its keys (one row per
configuration). ``tests/service/test_db.py`` holds the invariant instead.

``ix_trial_pending``: the pending trials' ids. A claim takes the oldest pending trials; by
``(status, id)`` PostgreSQL's planner, which assumes the pending rows spread evenly, walked the
primary key past every trial claimed before (26 ms of a 500-trial claim with 50,000 behind it,
growing with the sweep). The partial index holds only what is pending: 5 ms.

Revision ID: 0006
Revises: 0005
Create Date: 2026-12-17 02:40:00
"""

import sqlalchemy as sa

from alembic import op

revision = "0006"
down_revision = "0005"
branch_labels = None
depends_on = None

# (table, constraint, column, referenced table, ON DELETE); on SQLite (foreign keys on) a table is
# copied and dropped to lose a key, so the table referring to ``trial`` goes first
KEYS = (
    ("sweep_trial", "fk_sweep_trial_sweep_id_sweep", "sweep_id", "sweep", "CASCADE"),
    ("sweep_trial", "fk_sweep_trial_trial_id_trial", "trial_id", "trial", None),
    ("trial", "fk_trial_config_id_config", "config_id", "config", None),
)
PENDING = sa.text("status = 'pending'")


def upgrade() -> None:
    for table in ("sweep_trial", "trial"):
        with op.batch_alter_table(table) as batch:
            for _, name, _, _, _ in (k for k in KEYS if k[0] == table):
                batch.drop_constraint(name, type_="foreignkey")
    op.create_index("ix_trial_pending", "trial", ["id"], postgresql_where=PENDING, sqlite_where=PENDING)


def downgrade() -> None:
    op.drop_index("ix_trial_pending", "trial")
    for table in ("trial", "sweep_trial"):
        with op.batch_alter_table(table) as batch:
            for _, name, column, referred, ondelete in (k for k in KEYS if k[0] == table):
                batch.create_foreign_key(name, referred, [column], ["id"], ondelete=ondelete)
