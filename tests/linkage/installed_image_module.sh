#!/usr/bin/env bash
# Installs the build like a user would and checks where ribrender finds the image library's
# module (ribfarm-oiio.so, in lib/ribfarm): --help loads no OpenImageIO; a colour TIFF is
# written without it (libtiff alone) but a PNG through it; without the module a PNG render
# stops naming it and where it looked. A sanitized build loads the module at every render's
# start (renderer/ribrender/main.cpp says why), so there the TIFF render needs it too.
#   installed_image_module.sh CMAKE BUILD_DIR plain|sanitized
set -euo pipefail
cmake=$1 build=$2 kind=$3

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
"$cmake" --install "$build" --prefix "$prefix" >/dev/null
module=$(find "$prefix" -name ribfarm-oiio.so)
[[ $module == "$prefix"/lib*/ribfarm/ribfarm-oiio.so ]] || { echo "module installed as '$module'" >&2; exit 1; }

scene() {  # scene FILE TYPE: a small sphere displayed to FILE
  cat <<RIB
Format 16 12 1
Display "$1" "file" "rgba"
Projection "perspective" "fov" 40
Translate 0 0 5
WorldBegin
Surface "matte"
Sphere 1 -1 1 360
WorldEnd
RIB
}
scene sphere.tif >"$work/tiff.rib"
scene sphere.png >"$work/png.rib"
loads_oiio() { grep -q "calling init: .*libOpenImageIO" "$1"; }

cd "$work"
LD_DEBUG=libs "$prefix/bin/ribrender" --help >/dev/null 2>"$work/help.log"
if grep -q "libOpenImageIO" "$work/help.log"; then
  echo "ribrender --help loaded OpenImageIO" >&2
  exit 1
fi
LD_DEBUG=libs "$prefix/bin/ribrender" tiff.rib 2>"$work/tiff.log"
test -s sphere.tif
if [[ $kind == plain ]] && loads_oiio "$work/tiff.log"; then
  echo "the TIFF render loaded OpenImageIO" >&2
  exit 1
fi
LD_DEBUG=libs "$prefix/bin/ribrender" png.rib 2>"$work/png.log"
loads_oiio "$work/png.log" || { echo "the PNG render did not load OpenImageIO" >&2; exit 1; }
test -s sphere.png

rm "$module" sphere.png
if "$prefix/bin/ribrender" png.rib 2>"$work/missing.log"; then
  echo "ribrender rendered a PNG without its image module" >&2
  exit 1
fi
grep -F "cannot load the image library ribfarm-oiio.so" "$work/missing.log" >/dev/null
grep -F "$(dirname "$module")" "$work/missing.log" >/dev/null || { cat "$work/missing.log" >&2; exit 1; }
test ! -e sphere.png
if [[ $kind == plain ]]; then
  rm sphere.tif
  "$prefix/bin/ribrender" tiff.rib 2>"$work/tiff-alone.log" || { cat "$work/tiff-alone.log" >&2; exit 1; }
  test -s sphere.tif
fi
echo "installed ribrender ($kind build) loads its image module when an image needs it, and says where it looked without it"
