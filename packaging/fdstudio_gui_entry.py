"""PyInstaller's entry script of the windowed program ``fdstudio-gui`` (no console on
Windows and macOS): the same function as the ``fdstudio-gui`` gui-scripts entry point
of the wheel, ``fdstudio.launch:main``."""

import sys

from fdstudio.launch import main

if __name__ == "__main__":
    sys.exit(main())
