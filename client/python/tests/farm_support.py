"""What the package's tests share: the project's programs (their paths come from ctest's
environment, RIBFARM_BIN_<NAME>), images read as pixels, and a farm on loopback: a
coordinator (CURVE, with the key files of `ribfarm keygen`, and a RIB port) and one worker."""
import os
import shutil
import socket
import subprocess
import time

import pytest

SOURCE_DIR = os.environ.get("RIBFARM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", "..", ".."))


def program(name):
    """The path of a project program, or a skip naming what is missing."""
    path = os.environ.get("RIBFARM_BIN_" + name.upper().replace("-", "_"))
    if not path or not os.access(path, os.X_OK):
        pytest.skip(f"{name} is not found (ctest gives its path as RIBFARM_BIN_{name.upper().replace('-', '_')})")
    return path


def pixels(path):
    """(width, height, channels, flat float list) of an image file, read with OpenImageIO."""
    oiio = pytest.importorskip("OpenImageIO", reason="python3-openimageio reads the rendered frames")
    image = oiio.ImageInput.open(path)
    assert image is not None, f"{path}: {oiio.geterror()}"
    spec = image.spec()
    data = image.read_image(format="float")
    image.close()
    return spec.width, spec.height, spec.nchannels, [float(x) for x in data.flatten()]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for(condition, what, seconds=60.0):
    """Polls `condition` until it gives a true value (which is returned), at most `seconds`."""
    end = time.monotonic() + seconds
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() > end:
            raise AssertionError(f"{what}: not within {seconds} s")
        time.sleep(0.1)


def keygen(ribfarm, name):
    subprocess.run([ribfarm, "keygen", "-o", name], check=True, capture_output=True)
    return name + ".key", name + ".pub"


class Farm:
    """A coordinator and `workers` workers on loopback, CURVE on, the RIB port open (to streams
    that give `rib_token` only, when there is one); its output root is `root`. Stop it with
    stop() (the fixture does)."""

    def __init__(self, root, workers=1, threads=2, rib_token=None):
        import ribfarm

        self.root = root
        ribfarm_bin = program("ribfarm")
        keys = os.path.join(root, "keys")
        authorized = os.path.join(keys, "authorized")
        os.makedirs(authorized)
        coordinator_key, self.coordinator_pub = keygen(ribfarm_bin, os.path.join(keys, "coordinator"))
        self.client_key, client_pub = keygen(ribfarm_bin, os.path.join(keys, "client"))
        worker_key, worker_pub = keygen(ribfarm_bin, os.path.join(keys, "worker"))
        for pub in (client_pub, worker_pub):
            shutil.copy(pub, authorized)
        self.endpoint = f"tcp://127.0.0.1:{free_port()}"
        self.rib_port = free_port()
        self.processes = []
        self.logs = []
        token = []
        if rib_token:
            with open(os.path.join(keys, "rib-token"), "w") as f:
                f.write(rib_token + "\n")
            token = ["--rib-token-file", f.name]
        self._start([program("ribfarm-coordinator"), "--listen", self.endpoint, "--state", os.path.join(root, "state"),
                     "--output-root", root, "--rib-port", str(self.rib_port), "--curve-key", coordinator_key,
                     "--authorized-keys", authorized, "--quiet"] + token, "coordinator")
        for k in range(workers):
            self._start([program("ribfarm-worker"), "--coordinator", self.endpoint, "--cache",
                         os.path.join(root, f"cache-{k}"), "--threads", str(threads), "--name", f"pytest-{k}",
                         "--coordinator-key", self.coordinator_pub, "--key", worker_key, "--quiet"], f"worker-{k}")
        self.client = ribfarm.Client(self.endpoint, coordinator_key=self.coordinator_pub, key=self.client_key)
        wait_for(lambda: len(self._workers_or_none()) == workers, "the workers joining the coordinator")

    def _workers_or_none(self):
        import ribfarm

        for p in self.processes:
            assert p.poll() is None, f"a farm process ended ({p.args[0]}, exit {p.returncode}): {self.log_text()}"
        try:
            return self.client.workers()
        except ribfarm.Unreachable:
            return []

    def _start(self, args, name):
        log = open(os.path.join(self.root, name + ".log"), "wb")
        self.logs.append(log.name)
        self.processes.append(subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL))

    def log_text(self):
        return "\n".join(open(name, errors="replace").read()[-2000:] for name in self.logs)

    def stop(self):
        for p in self.processes:
            p.terminate()
        for p in self.processes:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


@pytest.fixture
def farm(tmp_path):
    """A Farm in the test's folder, stopped after the test."""
    pytest.importorskip("zmq", reason="ribfarm.Client needs pyzmq (Debian: python3-zmq)")
    pytest.importorskip("google.protobuf", reason="ribfarm.Client needs protobuf (Debian: python3-protobuf)")
    f = Farm(str(tmp_path))
    yield f
    f.stop()
