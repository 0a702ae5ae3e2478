"""The results store: models, engine and sessions, the trial queue, result queries, spec expansion over plain data."""
