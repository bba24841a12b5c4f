"""The files a RIB file's job takes along (ribfarm.job_source), as `ribfarm submit` finds them:
archives followed into what they read, shader names as NAME.sl with its #includes, names on
the search paths the RIB sets; not the frames a Display writes, nor names outside the tree."""
from ribfarm.job_source import referenced_files


def test_the_files_a_scene_refers_to(tmp_path):
    files = {
        "scene.rib": 'Option "searchpath" "string shader" ["shaders:&"]\nDisplay "out.tif" "file" "rgba"\n'
                     'WorldBegin\nSurface "stripes" "string texturename" "maps/wood.tif"\n'
                     'ReadArchive "parts/table.rib"\nReadArchive "../outside.rib"\nWorldEnd\n',
        "out.tif": "an earlier frame",
        "shaders/stripes.sl": '#include "common.h"\nsurface stripes() { Ci = Cs; }\n',
        "shaders/common.h": "/* shared */\n",
        "maps/wood.tif": "pixels",
        "parts/table.rib": 'ReadArchive "leg.rib"\n',
        "parts/leg.rib": "Sphere 1 -1 1 360\n",
        "unused.rib": "Sphere 1 -1 1 360\n",
    }
    for name, text in files.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(text)
    (tmp_path.parent / "outside.rib").write_text("Sphere 1 -1 1 360\n")
    found = referenced_files(files["scene.rib"].encode(), str(tmp_path))
    assert sorted(found) == ["maps/wood.tif", "parts/leg.rib", "parts/table.rib", "shaders/common.h",
                             "shaders/stripes.sl"]
    assert found["parts/leg.rib"] == b"Sphere 1 -1 1 360\n"
