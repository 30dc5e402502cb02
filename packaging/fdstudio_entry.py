"""PyInstaller's entry script: the same ``main`` as the ``fdstudio`` console command.

``fdstudio/__main__.py`` uses relative imports, so it cannot be the frozen top-level
script itself; this file imports it as part of the package instead.
"""

import sys

from fdstudio.__main__ import main

if __name__ == "__main__":
    sys.exit(main())
