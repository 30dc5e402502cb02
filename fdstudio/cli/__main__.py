"""``python -m fdstudio.cli``: the command line alone (``python -m fdstudio`` also opens
the window)."""

import sys

from fdstudio.cli.entry import main

if __name__ == "__main__":
    sys.exit(main())
