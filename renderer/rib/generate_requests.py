#!/usr/bin/env python3
"""Generates the code that knows the RenderMan Interface's requests from Requests.ri.

  generate_requests.py tables DESCRIPTION OUTDIR
      RequestIds.h (the ids), RequestTable.inc (each request's row of the table in
      RequestId.cpp) and ArgumentViews.h (named views of a request's arguments)
  generate_requests.py c-api DESCRIPTION RI_H_TEMPLATE OUTDIR
      ri.h (the template with the request prototypes in place of @RI_REQUESTS@) and
      RiRequests.cpp (the entry points of every request not marked custom)
  generate_requests.py python DESCRIPTION OUTFILE
      the request table of the Python package's ribfarm.ri (client/python/ribfarm/_requests.py)

Requests.ri describes its own format. Python 3 without packages, like tools/.
"""
import re
import sys
from pathlib import Path

CATEGORIES = ["option", "attribute", "transform", "primitive", "block", "resource", "texture", "control"]
FAMILIES = ["quadric", "polygon", "patch", "nupatch", "subdivision", "points", "curves", "blobby"]
SCOPES = ["any", "outside-world", "world", "if"]
ROLES = {"shader": "Shader", "archive": "Archive", "texture-in": "TextureRead", "texture-out": "TextureMade"}

# C type -> RIB slot; arrays are the element type with [count].
SCALAR_SLOTS = {
    "RtFloat": "f", "RtInt": "i", "RtBoolean": "i", "RtToken": "s", "RtString": "s",
    "RtFilterFunc": "s", "RtErrorHandler": "s", "RtLightHandle": "h", "RtObjectHandle": "h",
    "RtColor": "F", "RtPoint": "F3", "RtBound": "F6", "RtMatrix": "F16", "RtBasis": "B",
}
ARRAY_SLOTS = {"RtFloat": "F", "RtInt": "I", "RtToken": "S", "RtString": "S"}
# RIB slot -> (C++ type a view returns, the alternative it holds)
VIEW_TYPES = {
    "f": ("float", "float"), "i": ("int32_t", "int32_t"), "s": ("const std::string&", "std::string"),
    "h": ("const Arg&", None), "B": ("const Arg&", None), "F": ("const FloatArray&", "FloatArray"),
    "I": ("const IntArray&", "IntArray"), "S": ("const StringArray&", "StringArray"),
}


class DescriptionError(Exception):
    pass


class Argument:
    """One argument of the C call; `slot` is its RIB slot, None when it is in the C call only."""

    def __init__(self, ctype, name, count=None, c_only=False, packed=None, made_handle=False):
        self.ctype, self.name, self.count, self.c_only = ctype, name, count, c_only
        self.packed = packed  # names of the C floats packed into this RIB array
        self.made_handle = made_handle
        self.role = None
        self.values = None  # (what, [values], empty allowed)
        self.slot = None

    def __repr__(self):
        return f"{self.ctype} {self.name}"


class Request:
    def __init__(self, name, category, family, flags, c_args, rib_args, doc, section):
        self.name, self.category, self.family, self.flags = name, category, family, flags
        self.c_args, self.rib_args, self.doc, self.section = c_args, rib_args, doc, section
        self.has_params = any(a.ctype == "..." for a in c_args)

    def flag(self, key, default=None):
        return self.flags.get(key, default)

    def positional(self):
        return [a for a in self.rib_args if a.slot and a.slot != "P"]

    def signature(self):
        slots = [a.slot for a in self.rib_args if a.slot]
        full = " ".join(slots)
        if "or-first" not in self.flags:
            return full
        short = [a.slot for a in self.positional()][: int(self.flags["or-first"])]
        if self.has_params:
            short.append("P")
        return full + "|" + " ".join(short)


def split_top(text, sep=","):
    """Splits at `sep` outside brackets."""
    parts, depth, start = [], 0, 0
    for i, c in enumerate(text):
        if c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        elif c == sep and depth == 0:
            parts.append(text[start:i].strip())
            start = i + 1
    last = text[start:].strip()
    if last:
        parts.append(last)
    return parts


ARG = re.compile(r"^(\w+)\s+(\w+)(?:\[([^\]]*)\])?((?:\s+[\w-]+(?:\([^)]*\))?)*)$")


def parse_argument(text, where):
    if text == "...":
        a = Argument("...", "params")
        a.slot = "P"
        return a
    if text.startswith("->"):
        ctype, name = text[2:].split()
        a = Argument(ctype, name, made_handle=True)
        a.slot = SCALAR_SLOTS[ctype]
        return a
    if text.startswith("{"):
        inner, name = text[1:].split("}")
        floats = [parse_argument(t, where) for t in split_top(inner)]
        if any(f.ctype != "RtFloat" or f.count is not None for f in floats):
            raise DescriptionError(f"{where}: only RtFloat scalars pack into an array")
        a = Argument("RtFloat", name.strip(), packed=[f.name for f in floats])
        a.slot = f"F{len(floats)}"
        return a
    c_only = text.startswith("(")
    if c_only:
        text = text[1:-1].strip()
    m = ARG.match(text)
    if not m:
        raise DescriptionError(f"{where}: cannot read argument \"{text}\"")
    ctype, name, count, extras = m.group(1), m.group(2), m.group(3), m.group(4)
    a = Argument(ctype, name, count, c_only)
    for extra in re.findall(r"[\w-]+(?:\([^)]*\))?", extras):
        if extra in ROLES:
            a.role = ROLES[extra]
        elif "(" in extra:
            what, values = extra[:-1].split("(")
            words = values.split("|")
            a.values = (what, [w for w in words if w != '""'], '""' in words)
        else:
            raise DescriptionError(f"{where}: unknown annotation \"{extra}\" of {name}")
    if not c_only:
        if count is not None:
            if ctype not in ARRAY_SLOTS:
                raise DescriptionError(f"{where}: no RIB array of {ctype}")
            a.slot = ARRAY_SLOTS[ctype]
        elif ctype in SCALAR_SLOTS:
            a.slot = SCALAR_SLOTS[ctype]
        # other types (callbacks, data pointers) only occur in custom C calls
    return a


def parse(path):
    requests, doc, section = [], [], None
    for number, raw in enumerate(Path(path).read_text().splitlines(), 1):
        where = f"{path}:{number}"
        line = raw.strip()
        if line.startswith("///"):
            doc.append(line[3:].strip())
            continue
        if line.startswith("##"):
            section = line[2:].strip()
            continue
        if not line or line.startswith("#"):
            continue
        head, _, body = line.partition(":")
        words = head.split()
        name, kind = words[0], words[1]
        category, _, family = kind.partition("/")
        if category not in CATEGORIES or (family and family not in FAMILIES):
            raise DescriptionError(f"{where}: unknown category \"{kind}\"")
        flags = {}
        for w in words[2:]:
            key, _, value = w.partition("=")
            flags[key] = value
        sides = split_top(body, "|") or [""]
        c_args = [parse_argument(t, where) for t in split_top(sides[0])]
        rib_args = [parse_argument(t, where) for t in split_top(sides[1])] if len(sides) > 1 else c_args
        r = Request(name, category, family or None, flags, c_args, rib_args, doc, section)
        if r.flag("scope", "any") not in SCOPES:
            raise DescriptionError(f"{where}: unknown scope \"{r.flag('scope')}\"")
        if "custom" not in flags and "rib-only" not in flags:
            for a in c_args:
                if a.slot is None and not a.c_only:
                    raise DescriptionError(f"{where}: {a} has no RIB form; mark it (C only) or the request custom")
        requests.append(r)
        doc = []
    names = [r.name for r in requests]
    for r in requests:
        if "opens" in r.flags and r.flags["opens"] not in names:
            raise DescriptionError(f"{r.name} opens a block that {r.flags['opens']}, no request, closes")
    return requests


def cpp_name(word):
    return "".join(part.capitalize() for part in word.split("-"))


# ---- tables --------------------------------------------------------------------------------

HEADER = "// Generated by renderer/rib/generate_requests.py from Requests.ri: edit those instead.\n"


def write_ids(requests, out):
    lines = [HEADER, "#pragma once", "#include <cstdint>", "", "namespace ribfarm::rib {", "",
             "enum class RequestId : uint8_t {"]
    lines += [f"  {r.name}," for r in requests]
    lines += ["};", "", f"inline constexpr int kRequestCount = {len(requests)};", "",
              "}  // namespace ribfarm::rib", ""]
    out.write_text("\n".join(lines))


def write_table(requests, out):
    closer_of = {r.flags["opens"]: r.name for r in requests if "opens" in r.flags}
    lines = [HEADER]
    for r in requests:
        files = [(k, a.role) for k, a in enumerate(r.positional()) if a.role]
        if files:
            rows = ", ".join(f"{{{k}, FileRole::{role}}}" for k, role in files)
            lines.append(f"constexpr FileArgument k{r.name}Files[] = {{{rows}}};")
        for k, a in enumerate(r.positional()):
            if a.values:
                words = ", ".join(f'"{w}"' for w in a.values[1])
                lines.append(f"constexpr std::string_view k{r.name}Values{k}[] = {{{words}}};")
        sets = [(k, a.values) for k, a in enumerate(r.positional()) if a.values]
        if sets:
            rows = ", ".join(f'{{{k}, "{v[0]}", k{r.name}Values{k}, {str(v[2]).lower()}}}' for k, v in sets)
            lines.append(f"constexpr ValueSet k{r.name}ValueSets[] = {{{rows}}};")
    lines.append("")
    lines.append("constexpr RequestEntry kEntries[kRequestCount] = {")
    for r in requests:
        if "opens" in r.flags:
            block, partner = "BlockRole::Opens", f"RequestId::{r.flags['opens']}"
        elif r.name in closer_of:
            block, partner = "BlockRole::Closes", f"RequestId::{closer_of[r.name]}"
        else:
            block, partner = "BlockRole::None", f"RequestId::{r.name}"
        family = f"PrimitiveFamily::{cpp_name(r.family)}" if r.family else "PrimitiveFamily::None"
        files = f"k{r.name}Files" if any(a.role for a in r.positional()) else "{}"
        values = f"k{r.name}ValueSets" if any(a.values for a in r.positional()) else "{}"
        lines.append(
            f'    {{"{r.name}", "{r.signature()}", RequestCategory::{cpp_name(r.category)}, {family}, '
            f'RequestScope::{cpp_name(r.flag("scope", "any"))}, {block}, {partner}, '
            f'{str("motion" in r.flags).lower()}, {files}, {values}}},')
    lines.append("};")
    out.write_text("\n".join(lines) + "\n")


def write_views(requests, out):
    lines = [HEADER, "#pragma once",
             "// A request's positional arguments by their RISpec names: request.arg<SphereArgs>().radius().",
             "// The reader has matched them to the signature, so each is of the type its name says.",
             "#include <variant>", "", '#include "renderer/rib/Request.h"', "", "namespace ribfarm::rib {", ""]
    for r in requests:
        slots = r.positional()
        if not slots:
            continue
        lines.append(f"struct {r.name}Args {{")
        lines.append(f"  static constexpr RequestId id = RequestId::{r.name};")
        lines.append("  const Request& request;")
        if "or-first" in r.flags:
            n = int(r.flags["or-first"])
            lines.append(f"  // The long form: more than the first {n} arguments given.")
            lines.append(f"  bool full() const {{ return request.args.size() > {n}; }}")
        for k, a in enumerate(slots):
            ctype, alternative = VIEW_TYPES[a.slot[0]]
            value = f"request.args[{k}]" if alternative is None else f"std::get<{alternative}>(request.args[{k}])"
            lines.append(f"  {ctype} {a.name}() const {{ return {value}; }}")
        lines.append("};")
        lines.append("")
    lines += ["}  // namespace ribfarm::rib", ""]
    out.write_text("\n".join(lines))


# ---- the C API -----------------------------------------------------------------------------

V_PARAMS = "RtInt n, RtToken tokens[], RtPointer values[]"


def c_params(r, with_names=True, varargs=False, unused=()):
    """The C parameter list: the V form's (n, tokens, values), or "..." for the vararg form."""
    parts = []
    for a in r.c_args:
        if a.made_handle:
            continue
        if a.ctype == "...":
            parts.append("..." if varargs else V_PARAMS)
            continue
        if a.packed:
            parts += [f"RtFloat {p}" for p in a.packed]
            continue
        name = a.name if a.name not in unused else f"/*{a.name}*/"
        parts.append(f"{a.ctype} {name}[]" if a.count is not None else f"{a.ctype} {name}")
    if varargs and r.flag("varargs") == "floats":
        parts[-1] = "..."
    return ", ".join(parts) if parts else "void"


def result_type(r):
    for a in r.c_args:
        if a.made_handle:
            return a.ctype
    return r.flag("returns", "RtVoid")


def has_vararg_form(r):
    return r.has_params or r.flag("varargs") == "floats"


def wrap(text, indent, width=110):
    """Breaks a declaration after commas so lines stay under `width`."""
    if len(text) <= width:
        return [text]
    lines, line = [], ""
    for piece in re.split(r"(?<=, )", text):
        if line and len(line) + len(piece.rstrip()) > width:
            lines.append(line.rstrip())
            line = " " * indent + piece
        else:
            line += piece
    lines.append(line.rstrip())
    return lines


def prototypes(requests):
    lines, section = [], None
    for r in requests:
        if "rib-only" in r.flags:
            continue
        if r.section != section:
            section = r.section
            lines += ["", f"/* ---- {section} " + "-" * max(4, 84 - len(section)) + " */", ""]
        if r.doc:
            lines.append("/* " + "\n * ".join(r.doc) + " */")
        names = [f"Ri{r.name}"] + ([f"Ri{r.name}V"] if has_vararg_form(r) else [])
        for fn in names:
            decl = f"RI_API {result_type(r)} {fn}({c_params(r, varargs=fn == names[0] and len(names) > 1)});"
            lines += wrap(decl, len(f"RI_API {result_type(r)} {fn}("))
    return "\n".join(lines[1:])


def count_expression(expr, args_by_name):
    """A count of the description as C++: sum(a) becomes total(a, <a's own count>)."""
    def replace(m):
        inner = m.group(1)
        return f"total({inner}, {count_expression(args_by_name[inner].count, args_by_name)})"
    return re.sub(r"sum\((\w+)\)", replace, expr)


def arg_value(a, args_by_name):
    if a.packed:
        return "rib::FloatArray{" + ", ".join(a.packed) + "}"
    if a.made_handle:
        return a.name
    if a.count is not None:
        convert = {"RtFloat": "floats", "RtInt": "ints", "RtToken": "strings", "RtString": "strings"}[a.ctype]
        return f"{convert}({a.name}, {count_expression(a.count, args_by_name)})"
    return {
        "RtFloat": a.name, "RtInt": a.name, "RtBoolean": f"RtInt({a.name})", "RtToken": f"text({a.name})",
        "RtString": f"text({a.name})", "RtFilterFunc": f"filter({a.name})", "RtColor": f"floats({a.name}, c.colorComponents())",
        "RtPoint": f"floats({a.name}, 3)", "RtBound": f"floats({a.name}, 6)", "RtMatrix": f"matrix({a.name})",
        "RtBasis": f"basis({a.name})", "RtLightHandle": f"c.light({a.name})", "RtObjectHandle": f"c.object({a.name})",
    }[a.ctype]


def entry_points(r):
    args_by_name = {a.name: a for a in r.c_args}
    values = [arg_value(a, args_by_name) for a in r.rib_args if a.slot and a.slot != "P"]
    made = next((a for a in r.c_args if a.made_handle), None)
    needs_context = made is not None or any("c." in v for v in values)
    used = " ".join(values) + " " + r.flag("vertices", "")
    unused = {a.name for a in r.c_args if a.c_only and not re.search(rf"\b{a.name}\b", used)}
    fn = f"Ri{r.name}V" if has_vararg_form(r) else f"Ri{r.name}"
    result = result_type(r)
    out = [f"{result} {fn}({c_params(r, unused=unused)}) {{"]
    extra = ", {n, tokens, values}" if r.has_params else ""
    if "vertices" in r.flags:
        extra += f", {r.flags['vertices']}"
    submit_id = f"RequestId::{r.name}"
    if made:
        new = "newLight" if made.ctype == "RtLightHandle" else "newObject"
        out += [f"  int32_t {made.name} = 0;",
                f"  bool written = submit({submit_id}, [&](Context& c) {{",
                f"    {made.name} = c.{new}();",
                f"    return Args{{{', '.join(values)}}};",
                f"  }}{extra});",
                f"  return written ? handleFromNumber({made.name}) : nullptr;"]
    elif not values and not extra:
        out.append(f"  submit({submit_id});")
    else:
        capture = "[&](Context& c)" if needs_context else "[&]"
        out.append(f"  submit({submit_id}, {capture} {{ return Args{{{', '.join(values)}}}; }}{extra});")
    out.append("}")
    if has_vararg_form(r):
        named = [a for a in r.c_args if not a.made_handle and a.ctype != "..."]
        call_args = []
        for a in named:
            call_args += a.packed or [a.name]
        ret = "return " if result != "RtVoid" else ""
        out.append(f"{result} Ri{r.name}({c_params(r, varargs=True)}) {{")
        if r.flag("varargs") == "floats":
            array, count = named[-1], named[-1].count
            before = call_args[:-1]
            out += ["  va_list args;", f"  va_start(args, {before[-1]});",
                    f'  guarded("{r.name}", [&] {{',
                    f"    std::vector<RtFloat> {array.name};",
                    f"    // floats arrive as doubles",
                    f"    for (RtInt k = 0; k < {count}; ++k) {array.name}.push_back(RtFloat(va_arg(args, double)));",
                    f"    Ri{r.name}V({', '.join(before + [array.name + '.data()'])});",
                    "  });", "  va_end(args);"]
        else:
            out += [f"  RI_COLLECT_PARAMS({call_args[-1]});", f"  {ret}Ri{r.name}V({', '.join(call_args + ['RI_PARAMS'])});"]
        out.append("}")
    return out


def write_c_api(requests, template, out_dir):
    text = Path(template).read_text()
    if "@RI_REQUESTS@" not in text:
        raise DescriptionError(f"{template} has no @RI_REQUESTS@")
    header = text.replace("@RI_REQUESTS@", prototypes(requests))
    (out_dir / "ri.h").write_text(header.replace("@GENERATED@", HEADER.strip().replace("// ", "")))
    lines = [HEADER.rstrip(),
             "// The C entry point of each request not marked custom: its C arguments as the request's",
             "// positional arguments (RiCall.h), and the vararg form collecting its pairs for the V form.",
             "#include <cstdarg>", "#include <vector>", "",
             '#include "client/ri/RiCall.h"', '#include "client/ri/ri.h"', "",
             "// RISpec puts a float parameter before \"...\" (RiSphere, RiCone): va_start on it is fine on",
             "// every ABI this builds for, but clang warns about the promotion.",
             "#if defined(__clang__)", '#pragma clang diagnostic ignored "-Wvarargs"', "#endif", "",
             "using namespace ribfarm::ri;", "using ribfarm::rib::RequestId;", "namespace rib = ribfarm::rib;", "",
             'extern "C" {', ""]
    for r in requests:
        if "custom" in r.flags or "rib-only" in r.flags:
            continue
        lines += entry_points(r)
    lines += ["", '}  // extern "C"', ""]
    (out_dir / "RiRequests.cpp").write_text("\n".join(lines))


# ---- the Python package's table -----------------------------------------------------------

def python_request(r):
    """One Request(...) row: the Python arguments (the C arguments the RIB carries, in C order,
    packed floats one by one), the RIB's positional order, and what else the writer needs."""
    rib_by_name = {a.name: a for a in r.rib_args if a.slot and a.slot != "P"}
    args, rib = [], []
    for a in r.c_args:
        if a.packed:
            args += [(p, "f") for p in a.packed]
        elif a.name in rib_by_name and not a.made_handle:
            args.append((a.name, rib_by_name[a.name].slot))
    for a in r.rib_args:
        if a.made_handle:
            rib.append("->" + a.name)
        elif a.packed:
            rib.append(tuple(a.packed))
        elif a.slot and a.slot != "P":
            rib.append(a.name)
    short = int(r.flags["or-first"]) if "or-first" in r.flags else None
    return (f"    Request({r.name!r}, {tuple(args)!r}, {tuple(rib)!r}, params={r.has_params}, "
            f"short={short!r}, opens={r.flags.get('opens')!r}, floats={r.flag('varargs') == 'floats'}),")


def write_python(requests, out):
    lines = [HEADER.replace("//", "#").rstrip(),
             '"""Every request of the RenderMan Interface as ribfarm.ri writes it.',
             "",
             "args: the Python function's positional arguments, (name, RIB slot); rib: the RIB's",
             "positional order (a tuple packs loose floats into one array, \"->name\" is a handle the",
             "call makes); params: it takes a parameter list; short: the RIB also takes the first",
             "`short` arguments alone; opens: the request that closes the block it opens; floats:",
             "its last array may come as loose floats.\"\"\"",
             "from collections import namedtuple", "",
             'Request = namedtuple("Request", "name args rib params short opens floats")', "",
             "REQUESTS = ("]
    lines += [python_request(r) for r in requests]
    lines += [")", ""]
    Path(out).write_text("\n".join(lines))


def main(argv):
    try:
        if len(argv) == 4 and argv[1] == "tables":
            requests = parse(argv[2])
            out = Path(argv[3])
            out.mkdir(parents=True, exist_ok=True)
            write_ids(requests, out / "RequestIds.h")
            write_table(requests, out / "RequestTable.inc")
            write_views(requests, out / "ArgumentViews.h")
        elif len(argv) == 5 and argv[1] == "c-api":
            requests = parse(argv[2])
            out = Path(argv[4])
            out.mkdir(parents=True, exist_ok=True)
            write_c_api(requests, argv[3], out)
        elif len(argv) == 4 and argv[1] == "python":
            write_python(parse(argv[2]), argv[3])
        else:
            sys.exit(__doc__)
    except DescriptionError as e:
        sys.exit(f"generate_requests.py: {e}")


if __name__ == "__main__":
    main(sys.argv)
