"""a trial's CPU time beside its wall time

``trial.cpu_seconds``: the CPU time of the thread that ran the trial's steps. A trial's
``seconds`` is wall time, which a busy machine stretches (a sweep run at nice 19 beside a
test suite took 3.5 times its CPU time), so the estimate of a sweep's work is learnt from
the CPU time where a trial has one. Trials stored before have none.

Revision ID: 0004
Revises: 0003
Create Date: 2026-12-16 23:30:00
"""

import sqlalchemy as sa

from alembic import op

revision = "0004"
down_revision = "0003"
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.add_column("trial", sa.Column("cpu_seconds", sa.Float(), nullable=True))  # in place, on SQLite too


def downgrade() -> None:
    op.drop_column("trial", "cpu_seconds")
