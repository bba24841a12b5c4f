#include "References.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace ribfarm::rib {

void References::merge(const References& o) {
  archives.insert(o.archives.begin(), o.archives.end());
  shaders.insert(o.shaders.begin(), o.shaders.end());
  textures.insert(o.textures.begin(), o.textures.end());
  texturesMade.insert(o.texturesMade.begin(), o.texturesMade.end());
}

bool looksLikeTextureFile(std::string_view name) {
  static constexpr std::array<std::string_view, 16> kExtensions = {
      ".tex", ".tx", ".tdl", ".tif", ".tiff", ".exr", ".png", ".jpg", ".jpeg", ".hdr",
      ".shd", ".z", ".zfile", ".env", ".sm", ".bkm"};
  auto dot = name.rfind('.');
  if (dot == std::string_view::npos || name.size() - dot > 6) return false;
  std::string ext(name.substr(dot));
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return std::find(kExtensions.begin(), kExtensions.end(), ext) != kExtensions.end();
}

void collectReferences(const Request& r, References& out) {
  switch (r.id) {
    case RequestId::ReadArchive: out.archives.insert(r.s(0)); break;
    case RequestId::Procedural:
      if (r.s(0) == "DelayedReadArchive" && !r.sa(1).empty()) out.archives.insert(r.sa(1)[0]);
      break;
    case RequestId::Surface: case RequestId::Displacement: case RequestId::Atmosphere:
    case RequestId::Interior: case RequestId::Exterior: case RequestId::Imager:
    case RequestId::LightSource: case RequestId::AreaLightSource: case RequestId::Deformation:
      out.shaders.insert(r.s(0));
      break;
    case RequestId::MakeTexture: case RequestId::MakeBump: case RequestId::MakeLatLongEnvironment:
    case RequestId::MakeShadow:
      out.textures.insert(r.s(0));
      out.texturesMade.insert(r.s(1));
      break;
    case RequestId::MakeCubeFaceEnvironment:
      for (size_t k = 0; k < 6; ++k) out.textures.insert(r.s(k));
      out.texturesMade.insert(r.s(6));
      break;
    default: break;
  }
  for (const Parameter& p : r.params)
    if (const StringArray* s = p.strings())
      for (const std::string& v : *s)
        if (looksLikeTextureFile(v)) out.textures.insert(v);
}

}  // namespace ribfarm::rib
