import os
import sys

import pytest

# The package as it is in the tree (tests of the pip-installed package make their own venv).
sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, os.path.dirname(__file__))


@pytest.fixture
def farm(tmp_path):
    pytest.importorskip("zmq", reason="ribfarm.Client needs pyzmq (Debian: python3-zmq)")
    pytest.importorskip("google.protobuf", reason="ribfarm.Client needs protobuf (Debian: python3-protobuf)")
    from farm_support import Farm

    f = Farm(str(tmp_path))
    yield f
    f.stop()
