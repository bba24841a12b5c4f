"""The CURVE key files of `ribfarm keygen`, read as proto/CurveKeys.cpp reads them: one Z85 key
a line, blank lines and '#' comments skipped; a secret key file (NAME.key) holds the secret
alone, its public key derived from it, and must not be readable by others; a public key file
(NAME.pub) holds the public key."""
import os
import stat

import zmq
from zmq.utils import z85

from ribfarm.errors import RibFarmError


def _is_z85_key(text):
    if len(text) != 40:
        return False
    try:
        z85.decode(text.encode())
        return True
    except (ValueError, KeyError, IndexError):
        return False


def _key_lines(path):
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            lines = f.read().splitlines()
    except OSError:
        raise RibFarmError(f"{path}: cannot be read") from None
    keys = []
    for number, line in enumerate(lines, 1):
        text = line.strip(" \t\r")
        if not text or text.startswith("#"):
            continue
        if not _is_z85_key(text):
            raise RibFarmError(f"{path}:{number}: not a CURVE key (40 Z85 characters)")
        keys.append(text)
    if not keys:
        raise RibFarmError(f"{path}: holds no key")
    return keys


def _kind(path):
    """"public" or "secret" by the comment `ribfarm keygen` starts a file with, else ""."""
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            first = f.readline()
    except OSError:
        return ""
    if not first.startswith("#"):
        return ""
    if "CURVE public key" in first:
        return "public"
    if "CURVE secret key" in first:
        return "secret"
    return ""


def read_public_key_file(path):
    if _kind(path) == "secret":
        raise RibFarmError(f"{path}: a secret key file (its first line says so), where a public key file (NAME.pub) belongs")
    return _key_lines(path)[0]


def read_secret_key_file(path):
    """(public, secret) Z85 keys of a secret key file."""
    if _kind(path) == "public":
        raise RibFarmError(f"{path}: a public key file (its first line says so), where a secret key file (NAME.key) belongs")
    try:
        if os.stat(path).st_mode & (stat.S_IRWXO):
            raise RibFarmError(f"{path}: a secret key file must not be readable by others (chmod 600)")
    except OSError:
        pass  # _key_lines names the file
    secret = _key_lines(path)[0]
    try:
        public = zmq.curve_public(secret.encode()).decode()
    except zmq.ZMQError:
        raise RibFarmError(f"{path}: not a CURVE secret key") from None
    return public, secret


class CurveClientKeys:
    """The coordinator's public key and this client's pair, from their key files."""

    def __init__(self, coordinator_key_file, key_file):
        self.server_public = read_public_key_file(coordinator_key_file)
        self.public, self.secret = read_secret_key_file(key_file)

    def apply(self, socket):
        socket.curve_serverkey = self.server_public.encode()
        socket.curve_publickey = self.public.encode()
        socket.curve_secretkey = self.secret.encode()
