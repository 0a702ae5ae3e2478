"""The results database: models, engine and sessions, the trial queue, result queries."""
