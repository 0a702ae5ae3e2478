"""mlsweep's service side, one folder per layer: ``store`` (the results database, the queue,
spec expansion) <- {``api`` (HTTP), ``analysis`` (the report)} <- ``cli`` (the wiring); the
Ray worker is the top-level ``worker`` package. ``errors`` and ``settings`` are the base all
of them share; ``client`` talks to a running service over HTTP and imports none of them."""
