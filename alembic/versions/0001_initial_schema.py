"""initial schema

Revision ID: 0001
Revises:
Create Date: 2026-12-14 21:13:41.967066
"""

import sqlalchemy as sa

from alembic import op

revision = '0001'
down_revision = None
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table('config',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('hash', sa.String(length=64), nullable=False),
    sa.Column('env', sa.String(length=32), nullable=False),
    sa.Column('algorithm', sa.String(length=32), nullable=False),
    sa.Column('params', sa.JSON(), nullable=False),
    sa.Column('steps', sa.Integer(), nullable=False),
    sa.Column('curve_points', sa.Integer(), nullable=False),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_config')),
    sa.UniqueConstraint('hash', name=op.f('uq_config_hash'))
    )
    op.create_table('sweep',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('name', sa.String(length=200), nullable=False),
    sa.Column('spec', sa.JSON(), nullable=False),
    sa.Column('status', sa.String(length=16), nullable=False),
    sa.Column('created_at', sa.DateTime(timezone=True), nullable=False),
    sa.Column('updated_at', sa.DateTime(timezone=True), nullable=False),
    sa.Column('finished_at', sa.DateTime(timezone=True), nullable=True),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_sweep'))
    )
    op.create_index(op.f('ix_sweep_status'), 'sweep', ['status'], unique=False)
    op.create_table('sweep_config',
    sa.Column('sweep_id', sa.Integer(), nullable=False),
    sa.Column('config_id', sa.Integer(), nullable=False),
    sa.Column('position', sa.Integer(), nullable=False),
    sa.ForeignKeyConstraint(['config_id'], ['config.id'], name=op.f('fk_sweep_config_config_id_config')),
    sa.ForeignKeyConstraint(['sweep_id'], ['sweep.id'], name=op.f('fk_sweep_config_sweep_id_sweep'),
                            ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('sweep_id', 'config_id', name=op.f('pk_sweep_config'))
    )
    op.create_table('trial',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('config_id', sa.Integer(), nullable=False),
    sa.Column('seed', sa.Integer(), nullable=False),
    sa.Column('status', sa.String(length=16), nullable=False),
    sa.Column('attempts', sa.Integer(), nullable=False),
    sa.Column('worker', sa.String(length=200), nullable=True),
    sa.Column('node_id', sa.String(length=200), nullable=True),
    sa.Column('lease_expires_at', sa.DateTime(timezone=True), nullable=True),
    sa.Column('started_at', sa.DateTime(timezone=True), nullable=True),
    sa.Column('finished_at', sa.DateTime(timezone=True), nullable=True),
    sa.Column('total_return', sa.Float(), nullable=True),
    sa.Column('events', sa.Integer(), nullable=True),
    sa.Column('seconds', sa.Float(), nullable=True),
    sa.Column('curve', sa.LargeBinary(), nullable=True),
    sa.Column('error', sa.Text(), nullable=True),
    sa.ForeignKeyConstraint(['config_id'], ['config.id'], name=op.f('fk_trial_config_id_config')),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_trial')),
    sa.UniqueConstraint('config_id', 'seed', name='uq_trial_config_id_seed')
    )
    op.create_index('ix_trial_status_id', 'trial', ['status', 'id'], unique=False)
    op.create_table('sweep_trial',
    sa.Column('sweep_id', sa.Integer(), nullable=False),
    sa.Column('trial_id', sa.Integer(), nullable=False),
    sa.ForeignKeyConstraint(['sweep_id'], ['sweep.id'], name=op.f('fk_sweep_trial_sweep_id_sweep'), ondelete='CASCADE'),
    sa.ForeignKeyConstraint(['trial_id'], ['trial.id'], name=op.f('fk_sweep_trial_trial_id_trial')),
    sa.PrimaryKeyConstraint('sweep_id', 'trial_id', name=op.f('pk_sweep_trial'))
    )
    op.create_index(op.f('ix_sweep_trial_trial_id'), 'sweep_trial', ['trial_id'], unique=False)


def downgrade() -> None:
    op.drop_index(op.f('ix_sweep_trial_trial_id'), table_name='sweep_trial')
    op.drop_table('sweep_trial')
    op.drop_index('ix_trial_status_id', table_name='trial')
    op.drop_table('trial')
    op.drop_table('sweep_config')
    op.drop_index(op.f('ix_sweep_status'), table_name='sweep')
    op.drop_table('sweep')
    op.drop_table('config')
