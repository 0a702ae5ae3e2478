# One host: PostgreSQL, a Ray head, Ray workers, the service and a dispatcher.
#   docker compose -f deploy/docker-compose.yml up --scale ray-worker=3
# Only the service's port is published, on the host's loopback. Ray's ports stay
# inside the compose network: they run arbitrary code. Ray runs with token authentication
# (its default since 2.5x): set RAY_AUTH_TOKEN (e.g. `openssl rand -hex 32`) for every node.
services:
  db:
    image: postgres:15
    environment:
      POSTGRES_PASSWORD: ${POSTGRES_PASSWORD:?set POSTGRES_PASSWORD}
      POSTGRES_DB: mlsweep
    volumes:
      - pgdata:/var/lib/postgresql/data

  ray-head:
    image: mlsweep
    build: {context: .., dockerfile: deploy/Dockerfile}
    entrypoint: ["ray"]
    command: ["start", "--head", "--port=6379", "--num-cpus=1", "--include-dashboard=false",
              "--disable-usage-stats", "--block"]
    environment:
      RAY_AUTH_TOKEN: ${RAY_AUTH_TOKEN:?set RAY_AUTH_TOKEN}

  ray-worker:
    image: mlsweep
    entrypoint: ["ray"]
    command: ["start", "--address=ray-head:6379", "--num-cpus=1", "--disable-usage-stats", "--block"]
    environment:
      RAY_AUTH_TOKEN: ${RAY_AUTH_TOKEN:?set RAY_AUTH_TOKEN}
    depends_on: [ray-head]

  service:
    image: mlsweep
    command: ["serve", "--host", "0.0.0.0", "--port", "8000"]
    environment:
      MLSWEEP_DB: postgresql://postgres:${POSTGRES_PASSWORD}@db:5432/mlsweep
      RAY_ADDRESS: ray-head:6379
      MLSWEEP_API_TOKEN: ${MLSWEEP_API_TOKEN:?set MLSWEEP_API_TOKEN}
      RAY_AUTH_TOKEN: ${RAY_AUTH_TOKEN:?set RAY_AUTH_TOKEN}
    ports:
      - "127.0.0.1:8000:8000"
    depends_on: [db, ray-head]

  # more dispatchers on the same database (optional; the service has one already)
  dispatcher:
    image: mlsweep
    command: ["worker"]
    environment:
      MLSWEEP_DB: postgresql://postgres:${POSTGRES_PASSWORD}@db:5432/mlsweep
      RAY_ADDRESS: ray-head:6379
      RAY_AUTH_TOKEN: ${RAY_AUTH_TOKEN:?set RAY_AUTH_TOKEN}
    depends_on: [db, ray-head]
    deploy: {replicas: 0}

volumes:
  pgdata:
