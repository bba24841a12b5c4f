"""One request to the coordinator and its reply, as proto/Wire.cpp's callCoordinator makes it:
a fresh DEALER (CURVE when keys are given) sends one Envelope and waits for one back. A
socket monitor tells why no reply can come without waiting out the timeout: keys refused,
CURVE required or unexpected, nothing listening (after 1.5 s, the time a coordinator just
started gets to bind)."""
import socket as plain_socket
import time

import zmq
from zmq.utils.monitor import recv_monitor_message

from ribfarm import ribfarm_pb2 as pb
from ribfarm.errors import Unreachable

PROTOCOL_VERSION = 1
NOTHING_LISTENING_GRACE = 1.5
_MECHANISM_MISMATCH = getattr(zmq, "PROTOCOL_ERROR_ZMTP_MECHANISM_MISMATCH", 0x11000002)
_CRYPTOGRAPHIC = getattr(zmq, "PROTOCOL_ERROR_ZMTP_CRYPTOGRAPHIC", 0x11000001)
_EVENTS = (zmq.EVENT_CONNECT_RETRIED | zmq.EVENT_HANDSHAKE_SUCCEEDED | zmq.EVENT_HANDSHAKE_FAILED_NO_DETAIL
           | zmq.EVENT_HANDSHAKE_FAILED_PROTOCOL | zmq.EVENT_HANDSHAKE_FAILED_AUTH)


def _address(endpoint):
    return endpoint[6:] if endpoint.startswith("tcp://") else endpoint


def _plain_connect_fails(endpoint):
    """Why a plain TCP connect to a tcp:// endpoint fails; "" when it works or is not tcp."""
    if not endpoint.startswith("tcp://"):
        return ""
    host, _, port = _address(endpoint).rpartition(":")
    try:
        plain_socket.create_connection((host.strip("[]"), int(port)), timeout=1.5).close()
        return ""
    except (OSError, ValueError) as e:
        return getattr(e, "strerror", None) or str(e)


def _greeting_mechanism(endpoint):
    """The security mechanism ("NULL", "CURVE") the ZeroMQ peer at a tcp:// endpoint greets
    with (ZMTP 3): sent after our signature and major version alone, before it sees ours. ""
    when what answers is not ZeroMQ, or nothing does."""
    if not endpoint.startswith("tcp://"):
        return ""
    host, _, port = _address(endpoint).rpartition(":")
    greeting = b""
    try:
        with plain_socket.create_connection((host.strip("[]"), int(port)), timeout=0.5) as s:
            s.sendall(bytes([0xFF, 0, 0, 0, 0, 0, 0, 0, 1, 0x7F, 3]))
            while len(greeting) < 32:
                chunk = s.recv(64)
                if not chunk:
                    break
                greeting += chunk
    except (OSError, ValueError):
        pass
    if len(greeting) < 32 or greeting[0] != 0xFF or greeting[9] != 0x7F:
        return ""
    return greeting[12:32].rstrip(b"\0").decode("ascii", "replace")


class _Watch:
    def __init__(self, endpoint, curve):
        self.endpoint, self.curve = endpoint, curve
        self.at = f"the coordinator at {endpoint}"
        self.mechanism = None  # the peer's, once asked for

    def mismatch(self):
        if self.curve:
            return f"{self.at} does not talk CURVE: leave out the coordinator key and the key"
        return (f"{self.at} requires CURVE: give coordinator_key (its public key, coordinator.pub) and key "
                "(this client's secret key, whose public key the coordinator admits)")

    def failure(self, event, value):
        """(kind, message) of a monitor event that dooms the call, else None."""
        if event == zmq.EVENT_CONNECT_RETRIED:
            why = _plain_connect_fails(self.endpoint)
            if why:
                return ("nothing", f"nothing listens at {_address(self.endpoint)} ({why}): is the coordinator "
                                   "running, and is that its --listen endpoint?")
            return None
        if event == zmq.EVENT_HANDSHAKE_FAILED_AUTH:
            return ("refused", f"{self.at} refused this client's CURVE key (status {value}): its public key must be "
                               "among the coordinator's --authorized-keys")
        if event == zmq.EVENT_HANDSHAKE_FAILED_PROTOCOL:
            if value == _MECHANISM_MISMATCH:
                return ("mismatch", self.mismatch())
            if self.curve and _CRYPTOGRAPHIC <= value < 0x20000000:
                return ("refused", f"{self.at}: the CURVE handshake failed (protocol error {value}): is the "
                                   "coordinator key the coordinator's public key?")
            return ("other", f"the ZeroMQ handshake with {_address(self.endpoint)} failed (protocol error "
                             f"0x{value:08X}): is that the coordinator's --listen endpoint (not its --rib-port)?")
        if event == zmq.EVENT_HANDSHAKE_FAILED_NO_DETAIL:
            # The peer closed during the handshake: a CURVE server does so when a client's box
            # does not open with its key, and on a client without keys; its greeting tells which.
            if self.mechanism is None:
                self.mechanism = _greeting_mechanism(self.endpoint)  # once: libzmq retries often
            if self.mechanism and (self.mechanism == "CURVE") != self.curve:
                return ("mismatch", self.mismatch())
            if self.mechanism == "CURVE":
                return ("refused", f"{self.at} ended the CURVE handshake: is the coordinator key its public key "
                                   "(coordinator.pub)?")
            return ("other", f"{_address(self.endpoint)} closed the connection during the ZeroMQ handshake: is that "
                             "the coordinator's --listen endpoint (not its --rib-port)?")
        return None


def call_coordinator(context, endpoint, envelope, timeout, curve=None):
    """The reply Envelope to `envelope`; Unreachable with the reason when none comes."""
    sock = context.socket(zmq.DEALER)
    sock.setsockopt(zmq.LINGER, 0)
    if curve:
        curve.apply(sock)
    monitor = sock.get_monitor_socket(_EVENTS)
    sock.setsockopt(zmq.CONNECT_TIMEOUT, 1500)
    watch = _Watch(endpoint, curve is not None)
    try:
        sock.connect(endpoint)
        envelope.version = PROTOCOL_VERSION
        sock.send(envelope.SerializeToString())
        poller = zmq.Poller()
        poller.register(sock, zmq.POLLIN)
        poller.register(monitor, zmq.POLLIN)
        start = time.monotonic()
        deadline = start + timeout
        nothing = None  # (since, message): connects fail; counts once it lasts the grace
        while True:
            now = time.monotonic()
            if nothing and now >= max(nothing[0], start + NOTHING_LISTENING_GRACE):
                raise Unreachable(nothing[1])
            if now >= deadline:
                raise Unreachable(f"{watch.at} does not answer")
            ready = dict(poller.poll(max(1, int((deadline - now) * 1000))))
            if sock in ready:
                reply = pb.Envelope()
                try:
                    reply.ParseFromString(sock.recv())
                except Exception:  # protobuf's DecodeError: not ours, keep waiting
                    continue
                if reply.version == PROTOCOL_VERSION:
                    return reply
            if monitor in ready:
                event = recv_monitor_message(monitor)
                if event["event"] == zmq.EVENT_HANDSHAKE_SUCCEEDED:
                    nothing = None
                    continue
                failed = watch.failure(event["event"], event["value"])
                if failed and failed[0] == "nothing":
                    nothing = nothing or (time.monotonic(), failed[1])
                elif failed:
                    raise Unreachable(failed[1])
    finally:
        sock.disable_monitor()
        monitor.close(linger=0)
        sock.close(linger=0)
