"""Where a ribfarm.ri context writes: a file (gzip when its name ends in .gz), standard output,
or a coordinator's raw RIB port ("ribfarm://HOST:PORT"), which renders each frame as the
rest of the stream arrives and answers with one line when the stream ends."""
import socket
import sys

from ribfarm.errors import RibFarmError

STREAM_PREFIX = "ribfarm://"
TOKEN_PREFIX = "##ribfarm-token "


def parse_stream_address(name):
    """(host, port) of "ribfarm://HOST:PORT"."""
    address = name[len(STREAM_PREFIX):]
    host, sep, port = address.rpartition(":")
    if not sep or not host or not port.isdigit():
        raise RibFarmError(f"{name}: not ribfarm://HOST:PORT")
    return host.strip("[]"), int(port)


class FileOutput:
    def __init__(self, name):
        self.name = name
        self.gzip = name.endswith(".gz")
        try:
            self._file = open(name, "wb")
        except OSError as e:
            raise RibFarmError(f"{name}: cannot be written ({e.strerror})") from None

    def write(self, data):
        self._file.write(data)

    def frame_done(self):
        pass

    def close(self):
        self._file.close()
        return None


class StdoutOutput:
    name = "-"
    gzip = False

    def write(self, data):
        sys.stdout.buffer.write(data)

    def frame_done(self):
        sys.stdout.buffer.flush()

    def close(self):
        sys.stdout.buffer.flush()
        return None


class StreamOutput:
    """The coordinator's RIB port. With a token (its --rib-token-file's), the stream opens with
    the token line, which admits it from outside the port's networks."""

    gzip = False

    def __init__(self, name, token=None, timeout=60.0):
        self.name = name
        host, port = parse_stream_address(name)
        self._where = f"{host}:{port}"
        try:
            self._socket = socket.create_connection((host, port), timeout=timeout)
        except OSError as e:
            raise RibFarmError(f"{self._where}: {e.strerror or e}") from None
        if token:
            self.write((TOKEN_PREFIX + token + "\n").encode())

    def write(self, data):
        try:
            self._socket.sendall(data)
        except OSError as e:
            raise RibFarmError(f"{self._where}: the connection failed while sending ({e.strerror or e})") from None

    def frame_done(self):
        pass  # sendall has handed every byte to the connection

    def close(self):
        """The port's answer: "job N submitted"; RibFarmError with its words when it refused."""
        try:
            self._socket.shutdown(socket.SHUT_WR)
            answer = b""
            while True:
                chunk = self._socket.recv(4096)
                if not chunk:
                    break
                answer += chunk
        except OSError as e:
            raise RibFarmError(f"{self._where}: no answer from the RIB port ({e.strerror or e})") from None
        finally:
            self._socket.close()
        line = answer.decode("utf-8", "replace").strip()
        if not line.startswith("job ") and not line.startswith("error: "):
            raise RibFarmError(f"{self._where} gave no RIB port's answer: is it the coordinator's --rib-port?")
        if " submitted" not in line:
            raise RibFarmError(line)
        return line


def open_output(name, token=None):
    if name is None or name == "-":
        return StdoutOutput()
    if name.startswith(STREAM_PREFIX):
        return StreamOutput(name, token)
    return FileOutput(name)


def job_of_answer(answer):
    """The job id in a RIB port's "job N submitted"."""
    try:
        return int(answer.split()[1])
    except (IndexError, ValueError, AttributeError):
        raise RibFarmError(f"not a RIB port's answer: {answer!r}") from None
