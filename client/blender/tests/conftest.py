import os
import sys

# The ribfarm package and its tests' farm, as they are in the tree.
PYTHON = os.path.join(os.path.dirname(__file__), "..", "..", "python")
sys.path.insert(0, PYTHON)
sys.path.insert(0, os.path.join(PYTHON, "tests"))

from farm_support import farm  # noqa: E402,F401 (the fixture)
