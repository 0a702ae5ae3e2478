"""mlsweep's workers: the dispatcher that runs queued trials on Ray."""
