#!/usr/bin/env python3
"""Makes the add-on's zip, which Blender installs (Preferences > Add-ons > Install): the
ribfarm_blender folder with the ribfarm package (client/python/ribfarm) inside it, so the
add-on needs nothing installed into Blender's Python.
  build_addon.py OUT.zip"""
import os
import sys
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
PACKAGE = os.path.join(HERE, "..", "python", "ribfarm")


def add_tree(archive, folder, prefix):
    for root, dirs, files in os.walk(folder):
        dirs[:] = sorted(d for d in dirs if d != "__pycache__")
        for name in sorted(files):
            if name.endswith(".py"):
                path = os.path.join(root, name)
                archive.write(path, os.path.join(prefix, os.path.relpath(path, folder)))


def main(argv):
    if len(argv) != 2:
        sys.exit(__doc__)
    with zipfile.ZipFile(argv[1], "w", zipfile.ZIP_DEFLATED) as archive:
        add_tree(archive, os.path.join(HERE, "ribfarm_blender"), "ribfarm_blender")
        add_tree(archive, PACKAGE, os.path.join("ribfarm_blender", "ribfarm"))


if __name__ == "__main__":
    main(sys.argv)
