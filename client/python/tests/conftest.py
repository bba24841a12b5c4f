import os
import sys

# The package as it is in the tree (the README's test pip-installs it into a venv of its own).
sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, os.path.dirname(__file__))

from farm_support import farm  # noqa: E402,F401 (the fixture)
