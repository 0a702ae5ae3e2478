# One image for the service, the dispatchers and the Ray nodes.
#   docker build -f deploy/Dockerfile -t mlsweep .
FROM python:3.11-slim
WORKDIR /app
RUN apt-get update && apt-get install -y --no-install-recommends gcc && rm -rf /var/lib/apt/lists/*
COPY pyproject.toml constraints.txt README.md alembic.ini /src/
COPY core /src/core
COPY service /src/service
COPY worker /src/worker
COPY alembic /src/alembic
COPY specs /src/specs
COPY deploy deploy
# installed from its wheel, as a user would: the migrations and the specs travel inside it
RUN pip wheel --no-cache-dir --no-deps -w /wheels /src \
    && pip install --no-cache-dir -c /src/constraints.txt /wheels/mlsweep-*.whl && rm -rf /src /wheels \
    && python -c "import core; core.run_trial('cartpole', 'double_ac', {}, 10, 0, 1)"
# the last line compiles the numba kernels into the image's cache
EXPOSE 8000
ENTRYPOINT ["/app/deploy/start.sh"]
CMD ["serve", "--host", "0.0.0.0", "--port", "8000"]
