"""``python -m service.cli``: the same command line as ``mlsweep``."""

from service.cli.main import main

if __name__ == "__main__":
    raise SystemExit(main())
