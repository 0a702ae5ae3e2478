# One image for the service, the dispatchers and the Ray nodes.
#   docker build -f deploy/Dockerfile -t mlsweep .
FROM python:3.11-slim
WORKDIR /app
RUN apt-get update && apt-get install -y --no-install-recommends gcc && rm -rf /var/lib/apt/lists/*
COPY pyproject.toml constraints.txt README.md alembic.ini ./
COPY core core
COPY service service
COPY worker worker
COPY alembic alembic
COPY deploy deploy
COPY specs specs
# editable, as in development: the migrations are found beside the package
RUN pip install --no-cache-dir -c constraints.txt -e . \
    && python -c "import core; core.run_trial('cartpole', 'double_ac', {}, 10, 0, 1)"
# the last line compiles the numba kernels into the image's cache
EXPOSE 8000
ENTRYPOINT ["/app/deploy/start.sh"]
CMD ["serve", "--host", "0.0.0.0", "--port", "8000"]
