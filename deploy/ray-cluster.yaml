# `ray up deploy/ray-cluster.yaml`: a Ray cluster on machines you already have (the
# local provider), each running the mlsweep checkout in /opt/mlsweep with its .venv.
# The service runs on the head and reaches PostgreSQL at MLSWEEP_DB.
cluster_name: mlsweep
provider:
  type: local
  head_ip: 10.0.0.10            # the head machine
  worker_ips: [10.0.0.11, 10.0.0.12]
auth:
  ssh_user: mlsweep
min_workers: 2
max_workers: 2
setup_commands:
  # creates .venv with the pinned dependencies and checks the engine on this machine
  - cd /opt/mlsweep && ./dev test -q tests/core/test_trial.py
head_start_ray_commands:
  - /opt/mlsweep/.venv/bin/ray start --head --port=6379 --num-cpus=2 --include-dashboard=false --disable-usage-stats
  # the service, once Ray is up (MLSWEEP_DB and MLSWEEP_API_TOKEN from the head's environment)
  - >-
    cd /opt/mlsweep && RAY_ADDRESS=127.0.0.1:6379 MLSWEEP=.venv/bin/mlsweep
    nohup deploy/start.sh serve --port 8000 > /tmp/mlsweep.log 2>&1 &
worker_start_ray_commands:
  - /opt/mlsweep/.venv/bin/ray start --address=$RAY_HEAD_IP:6379 --num-cpus=2 --disable-usage-stats
