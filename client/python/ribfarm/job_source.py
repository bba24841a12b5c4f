"""The files a RIB file's job needs, found as `ribfarm submit` finds them (farm/JobPaths.h):
every name the RIB quotes that is a file of the tree under the RIB's directory, next to it or
on the search paths it sets (archives, textures), a shader name standing for NAME.sl or
NAME.rso; archives and shading-language sources are followed into the files they name.
Names found nowhere (the frames a Display writes, textures a frame makes) are left out.

The scan reads the RIB's quoted strings, so it finds the names of ASCII RIB; a binary RIB's
files are given to Client.submit as `files`."""
import os
import re

_QUOTED = re.compile(rb'"((?:[^"\\]|\\.)*)"')
_COMMENT = re.compile(rb"#[^\n]*")
_DISPLAY = re.compile(rb'\bDisplay\s+"((?:[^"\\]|\\.)*)"')
_SEARCHPATH = re.compile(rb'Option\s+"searchpath"((?:\s+"[^"]*"\s+(?:\[\s*"[^"]*"\s*\]|"[^"]*"))+)')
_INCLUDE = re.compile(rb'^\s*#\s*include\s+"([^"]+)"', re.M)


def is_safe_relative_path(path):
    if not path or path.startswith("/"):
        return False
    return all(part not in ("", "..") for part in path.split("/"))


def _search_dirs(rib):
    dirs = [""]
    for m in _SEARCHPATH.finditer(rib):
        values = re.findall(rb'\[\s*"([^"]*)"\s*\]', m.group(1))
        for value in values:
            for entry in value.decode("utf-8", "replace").split(":"):
                if entry not in ("", "&", "@", ".") and is_safe_relative_path(entry.rstrip("/")):
                    dirs.append(entry.rstrip("/"))
    return dirs


def _names(rib):
    """The quoted strings of RIB text outside comments, less the Display names."""
    outputs = {m.group(1) for m in _DISPLAY.finditer(rib)}
    text = b"\n".join(_COMMENT.sub(b"", line) if b'"' not in line else line for line in rib.split(b"\n"))
    names = []
    for m in _QUOTED.finditer(text):
        if m.group(1) not in outputs:
            names.append(m.group(1).decode("utf-8", "replace"))
    return names


def referenced_files(rib, root):
    """{path in the job: contents} of the files under `root` that RIB bytes `rib` needs."""
    found = {}
    pending = [(rib, "")]
    while pending:
        text, including = pending.pop()
        dirs = _search_dirs(text)
        for name in _names(text):
            for base in dict.fromkeys([including] + dirs):
                for candidate in (name, name + ".sl", name + ".rso"):
                    path = os.path.normpath(os.path.join(base, candidate)) if base else candidate
                    if path in found or not is_safe_relative_path(path):
                        continue
                    full = os.path.join(root, path)
                    if not os.path.isfile(full):
                        continue
                    with open(full, "rb") as f:
                        found[path] = f.read()
                    folder = os.path.dirname(path)
                    if path.endswith(".sl"):
                        for include in _INCLUDE.findall(found[path]):
                            pending.append((b'"' + include + b'"', folder))
                    elif not path.endswith((".tif", ".tiff", ".tex", ".tx", ".png", ".exr", ".jpg", ".rso")):
                        pending.append((found[path], folder))
    return found
