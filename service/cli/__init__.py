"""The command line: the one place that wires the store, the API, the worker and the analysis together."""
