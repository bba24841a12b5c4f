"""Writes requests as RIB, ASCII or binary (RISpec 3.2 appendix C), as renderer/rib/RibWriter
does: ASCII indented two spaces a block, floats in the shortest text that reads back as the
same 32-bit float; binary with each request and parameter token defined once."""
import math
import struct
import zlib

# A block deeper than this lines up with it, so text grows linearly with nesting.
DEEPEST_INDENT = 16


def float32(value):
    """The 32-bit float a reader makes of `value` (NaN, which RIB cannot hold, as 0)."""
    value = float(value)
    if math.isnan(value):
        return 0.0
    if math.isinf(value):
        return value
    try:
        return struct.unpack("<f", struct.pack("<f", value))[0]
    except OverflowError:
        return math.copysign(math.inf, value)


def float_text(value):
    v = float32(value)
    if math.isinf(v):
        return "1e999" if v > 0 else "-1e999"  # reads back as infinity
    if v == int(v) and abs(v) < 1e7:
        return str(int(v))
    for digits in range(6, 10):
        text = "%.*g" % (digits, v)
        if float32(float(text)) == v:
            return text
    return repr(v)


def string_text(s):
    out = ['"']
    for c in s:
        o = ord(c)
        if c == '"':
            out.append('\\"')
        elif c == "\\":
            out.append("\\\\")
        elif c == "\n":
            out.append("\\n")
        elif c == "\t":
            out.append("\\t")
        elif c == "\r":
            out.append("\\r")
        elif o < 0x20 or o == 0x7F:
            out.append("\\%03o" % o)
        else:
            out.append(c)
    out.append('"')
    return "".join(out)


class RibWriter:
    """Writes to `sink` (a callable taking bytes). Values arrive typed: ("f", 1.0), ("i", 2),
    ("s", "text"), ("F", [floats]), ("I", [ints]), ("S", [strings])."""

    def __init__(self, sink, binary=False, gzip=False):
        self._sink = sink
        self._binary = binary
        self._deflate = zlib.compressobj(wbits=31) if gzip else None
        self._depth = 0
        self._codes = {}
        self._tokens = {}

    def _put(self, data):
        if self._deflate:
            data = self._deflate.compress(data)
            if not data:
                return
        self._sink(data)

    def flush(self):
        """Pushes what is written through, so a reader at the other end sees every request."""
        if self._deflate:
            self._sink(self._deflate.flush(zlib.Z_SYNC_FLUSH))

    def close(self):
        if self._deflate:
            self._sink(self._deflate.flush(zlib.Z_FINISH))
            self._deflate = None

    def comment(self, text, structure=False):
        self._put(("##" if structure else "#").encode() + text.encode() + b"\n")

    def verbatim(self, text):
        self._put(text.encode())

    def request(self, code, name, args, params, opens=False, closes=False):
        """Writes request `name` (binary request `code`, 0-255) with positional `args` and
        `params`, (token, value) pairs."""
        if self._binary:
            self._binary_request(code, name, args, params)
            return
        if closes and self._depth > 0:
            self._depth -= 1
        parts = ["  " * min(self._depth, DEEPEST_INDENT) + name]
        if opens:
            self._depth += 1
        parts += [self._ascii_value(v) for v in args]
        for token, value in params:
            parts.append(string_text(token))
            parts.append(self._ascii_value(value))
        self._put((" ".join(parts) + "\n").encode())

    @staticmethod
    def _ascii_value(value):
        kind, v = value
        if kind == "f":
            return float_text(v)
        if kind == "i":
            return str(int(v))
        if kind == "s":
            return string_text(v)
        if kind == "F":
            return "[" + " ".join(float_text(x) for x in v) + "]"
        if kind == "I":
            return "[" + " ".join(str(int(x)) for x in v) + "]"
        return "[" + " ".join(string_text(x) for x in v) + "]"

    # --- binary ------------------------------------------------------------------------------

    @staticmethod
    def _bin_int(v, in_index_array=False):
        v = int(v)
        if in_index_array and v < 0:
            size = 4  # readers take short negatives there as unsigned
        elif -128 <= v <= 127:
            size = 1
        elif -32768 <= v <= 32767:
            size = 2
        elif -8388608 <= v <= 8388607:
            size = 3
        else:
            size = 4
        return bytes([0o200 + size - 1]) + (v & ((1 << (8 * size)) - 1)).to_bytes(size, "big")

    @staticmethod
    def _length(prefix, n):
        size = 1 if n < 1 << 8 else 2 if n < 1 << 16 else 3 if n < 1 << 24 else 4
        return bytes([prefix + size - 1]) + n.to_bytes(size, "big")

    def _bin_string(self, s):
        data = s.encode()
        head = bytes([0o220 + len(data)]) if len(data) < 16 else self._length(0o240, len(data))
        return head + data

    def _bin_token(self, s):
        out = b""
        if s not in self._tokens:
            if len(self._tokens) >= 65536:
                return self._bin_string(s)
            ident = len(self._tokens)
            self._tokens[s] = ident
            out += bytes([0o315 if ident < 256 else 0o316]) + ident.to_bytes(1 if ident < 256 else 2, "big")
            out += self._bin_string(s)
        ident = self._tokens[s]
        return out + bytes([0o317 if ident < 256 else 0o320]) + ident.to_bytes(1 if ident < 256 else 2, "big")

    def _bin_value(self, value, positional):
        kind, v = value
        if kind == "f":
            return b"\xa4" + struct.pack(">f", float32(v))
        if kind == "i":
            return self._bin_int(v)
        if kind == "s":
            return self._bin_string(v)
        if kind == "F":
            return self._length(0o310, len(v)) + struct.pack(">%df" % len(v), *(float32(x) for x in v))
        if kind == "I":
            return b"[" + b"".join(self._bin_int(x, positional) for x in v) + b"]"
        return b"[" + b"".join(self._bin_string(x) for x in v) + b"]"

    def _binary_request(self, code, name, args, params):
        out = b""
        if code not in self._codes:
            out += bytes([0o246, code]) + self._bin_string(name)
            self._codes[code] = name
        out += bytes([0o314, code])
        out += b"".join(self._bin_value(v, True) for v in args)
        for token, value in params:
            out += self._bin_token(token) + self._bin_value(value, False)
        self._put(out)
