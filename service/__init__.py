"""mlsweep's service side: settings, the results database, (soon) the HTTP API."""
