"""The RenderMan Interface in Python, as Pixar's prman.Ri and cgkit's ri have it: one function
per request with the C API's name and argument order (client/ri/ri.h; both are made from
renderer/rib/Requests.ri, whose table is _requests.py), writing RIB.

    from ribfarm import ri
    ri.Begin("scene.rib")            # or None / "-" (standard output), "ribfarm://HOST:PORT"
    ri.Display("out.tif", ri.RI_FILE, ri.RI_RGBA)
    ri.WorldBegin()
    ri.Sphere(1, -1, 1, 360, {"Cs": [1, 0, 0]})     # a dict, token/value pairs, or keywords
    ri.WorldEnd()
    ri.End()

A parameter list follows the positional arguments as a dict, as loose "token", value pairs,
or as keywords; a token may carry its declaration inline ("uniform float Kd"). Arrays are
any sequences of numbers, nested or flat (a matrix as 4 rows or 16 numbers). Counts that the
C API passes separately (the n of RiPolygon, RiMotionBegin) come from the lists. Handles
(RiLightSource, RiObjectBegin) are returned. `Option("rib", {"format": "binary",
"compression": "gzip"})` sets the encoding of the contexts begun after it, as in the C API.
A call that does not fit its request raises RiError naming the request.
"""
import sys

from ribfarm import ri_tokens
from ribfarm._requests import REQUESTS
from ribfarm.errors import RiError
from ribfarm.rib_output import open_output
from ribfarm.rib_writer import RibWriter
from ribfarm.ri_tokens import *  # noqa: F401,F403 (the RI_ tokens are this module's names)

__all__ = ["Begin", "End", "GetContext", "Context", "ArchiveRecord", "RiError"]
__all__ += [n for n in dir(ri_tokens) if n.startswith(("RI_", "Ri"))]
__all__ += [r.name for r in REQUESTS]

_FIXED_FLOATS = {"F3": 3, "F4": 4, "F6": 6, "F7": 7, "F8": 8, "F16": 16}
_CLOSERS = {r.opens for r in REQUESTS if r.opens}
_CODES = {r.name: k for k, r in enumerate(REQUESTS)}
_rib_options = {"format": "ascii", "compression": "none"}


class _Context:
    def __init__(self, name, token):
        self.output = open_output(name, token)
        self.writer = RibWriter(self.output.write, binary=_rib_options["format"] == "binary",
                                gzip=self.output.gzip or _rib_options["compression"] == "gzip")
        self.lights = 0
        self.objects = 0


_current = None


def _context(request):
    if _current is None:
        raise RiError(f"{request}: called outside RiBegin/RiEnd")
    return _current


def Begin(name=None, token=None):
    """Opens a context writing to `name`: None or "-" (standard output), a file (gzip when it
    ends in .gz), or "ribfarm://HOST:PORT" (a coordinator's RIB port; `token` is the port's
    --rib-token-file token, which admits the stream from outside its networks)."""
    global _current
    _current = _Context(name, token)


def End():
    """Closes the current context. For a stream, returns the coordinator's answer ("job N
    submitted"); raises RibFarmError with its words when it refused the job."""
    global _current
    c = _context("End")
    _current = None
    c.writer.close()
    return c.output.close()


def GetContext():
    return _current


def Context(handle):
    global _current
    _current = handle


def ArchiveRecord(type, text):
    """type RI_COMMENT ("#text"), RI_STRUCTURE ("##text") or RI_VERBATIM (the text as it is)."""
    c = _context("ArchiveRecord")
    if type == ri_tokens.RI_VERBATIM:
        c.writer.verbatim(text)
    elif type in (ri_tokens.RI_COMMENT, ri_tokens.RI_STRUCTURE):
        c.writer.comment(text, structure=type == ri_tokens.RI_STRUCTURE)
    else:
        raise RiError(f'ArchiveRecord: type "{type}" is none of comment, structure, verbatim')


# ---- values ------------------------------------------------------------------------------------

def _flat(value):
    if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__"):
        return [value]
    out = []
    for v in value:
        out += _flat(v)
    return out


def _number(request, name, v, integer):
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        try:
            v = float(v)  # numpy scalars, Blender's floats
        except (TypeError, ValueError):
            raise RiError(f"{request}: {name} is {v!r}, not a number") from None
    if integer:
        if isinstance(v, float) and not v.is_integer():
            raise RiError(f"{request}: {name} is {v!r}, not an integer")
        return int(v)
    return float(v)


def _positional(request, name, slot, value):
    """One positional argument as the writer takes it, checked against its RIB slot."""
    if slot == "f":
        return ("f", _number(request, name, value, False))
    if slot == "i":
        return ("i", _number(request, name, value, True))
    if slot == "s":
        if not isinstance(value, str):
            raise RiError(f"{request}: {name} is {value!r}, not a string")
        return ("s", value)
    if slot == "h":
        return ("s", value) if isinstance(value, str) else ("i", _number(request, name, value, True))
    if slot == "B" and isinstance(value, str):
        return ("s", value)
    items = _flat(value)
    if slot == "S":
        if not all(isinstance(x, str) for x in items):
            raise RiError(f"{request}: {name} must hold strings")
        return ("S", items)
    if slot == "I":
        return ("I", [_number(request, name, x, True) for x in items])
    floats = [_number(request, name, x, False) for x in items]
    want = 16 if slot == "B" else _FIXED_FLOATS.get(slot)
    if want is not None and len(floats) != want:
        raise RiError(f"{request}: {name} needs {want} numbers, not {len(floats)}")
    return ("F", floats)


def _param_value(request, token, value):
    items = _flat(value)
    if not items:
        raise RiError(f'{request}: parameter "{token}" has no value')
    if all(isinstance(x, str) for x in items):
        return ("S", items)
    if any(isinstance(x, str) for x in items):
        raise RiError(f'{request}: parameter "{token}" mixes strings and numbers')
    # Integers stay integers; the reader stores each parameter as its declaration says.
    if all(isinstance(x, int) and not isinstance(x, bool) for x in items):
        return ("I", items)
    return ("F", [_number(request, token, x, False) for x in items])


def _param_list(request, extra, keywords):
    """(token, value) pairs of the dicts, loose pairs and keywords after the positional args."""
    pairs = []
    k = 0
    while k < len(extra):
        item = extra[k]
        if isinstance(item, dict):
            pairs += list(item.items())
            k += 1
        elif isinstance(item, str) and k + 1 < len(extra):
            pairs.append((item, extra[k + 1]))
            k += 2
        elif item is None and k == len(extra) - 1:
            k += 1  # a closing RI_NULL, as C calls end
        else:
            raise RiError(f"{request}: {item!r} is not a parameter token (too many arguments?)")
    pairs += list(keywords.items())
    for token, _ in pairs:
        if not isinstance(token, str):
            raise RiError(f"{request}: parameter token {token!r} is not a string")
    return [(t, _param_value(request, t, v)) for t, v in pairs]


# ---- the requests --------------------------------------------------------------------------------

def _starts_params(arg):
    return isinstance(arg, (dict, str)) or arg is None


def _rib_option(args, keywords):
    """Option "rib": this library's output encoding, for the contexts begun after it."""
    for token, (_, value) in _param_list("Option", args[1:], keywords):
        key = token.split()[-1]
        if key not in _rib_options or value[0] not in (("ascii", "binary") if key == "format" else ("none", "gzip")):
            raise RiError(f'Option "rib": "{token}" {value!r} is none of "format" ascii|binary, "compression" none|gzip')
        _rib_options[key] = value[0]


def _call(r, args, keywords):
    if r.name == "Option" and args and args[0] == "rib":
        return _rib_option(args, keywords)
    c = _context(r.name)
    names = [a[0] for a in r.args]
    slots = dict(r.args)
    if r.floats and len(args) > 1 and all(isinstance(a, (int, float)) for a in args):
        args = (list(args),)  # MotionBegin(0, 1) as MotionBegin([0, 1])
    count = len(names)
    if r.short is not None and len(args) > r.short and _starts_params(args[r.short]):
        count = r.short  # the short form, then the parameter list
    given = list(args[:count])
    extra = args[count:]
    if not r.params and (extra or keywords):
        raise RiError(f"{r.name}: takes {len(names)} arguments ({', '.join(names) or 'none'}) and no parameter list")
    short = r.short if r.short is not None else len(names)
    if len(given) < len(names) and (len(given) != short or r.short is None):
        raise RiError(f"{r.name}: takes {len(names)} arguments ({', '.join(names)}), got {len(given)}")
    values = dict(zip(names, given))
    handle = None
    out = []
    for entry in r.rib:
        if isinstance(entry, tuple):
            if entry[0] in values:
                out.append(("F", [_number(r.name, n, values[n], False) for n in entry]))
        elif entry.startswith("->"):
            if r.name == "ObjectBegin":
                c.objects += 1
                handle = c.objects
            else:
                c.lights += 1
                handle = c.lights
            out.append(("i", handle))
        elif entry in values:
            out.append(_positional(r.name, entry, slots[entry], values[entry]))
    params = _param_list(r.name, extra, keywords) if r.params else []
    c.writer.request(_CODES[r.name], r.name, out, params, opens=r.opens is not None, closes=r.name in _CLOSERS)
    if r.name in ("FrameEnd", "WorldEnd"):
        c.writer.flush()
        c.output.frame_done()
    if r.name == "Declare":
        return values["name"]
    return handle


def _make(r):
    def request(*args, **keywords):
        return _call(r, args, keywords)

    request.__name__ = request.__qualname__ = r.name
    arguments = ", ".join(n for n, _ in r.args) + (", ...parameters" if r.params else "")
    request.__doc__ = f"Ri{r.name}({arguments}): writes a {r.name} request."
    return request


_module = sys.modules[__name__]
for _r in REQUESTS:
    setattr(_module, _r.name, _make(_r))
