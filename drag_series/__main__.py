"""``python -m drag_series``: the command line (see :mod:`drag_series.cli`)."""
from .cli import main

if __name__ == "__main__":
    raise SystemExit(main())
