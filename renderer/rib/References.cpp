#include "renderer/rib/References.h"

#include <algorithm>
#include <array>
#include <cctype>

#include "renderer/rib/ArgumentViews.h"

namespace ribfarm::rib {

void References::merge(const References& o) {
  archives.insert(o.archives.begin(), o.archives.end());
  shaders.insert(o.shaders.begin(), o.shaders.end());
  textures.insert(o.textures.begin(), o.textures.end());
  texturesMade.insert(o.texturesMade.begin(), o.texturesMade.end());
}

bool looksLikeTextureFile(std::string_view name) {
  static constexpr std::array<std::string_view, 17> kExtensions = {
      ".tex", ".tx", ".tdl", ".tif", ".tiff", ".exr", ".png", ".jpg", ".jpeg", ".hdr",
      ".shd", ".shad", ".z", ".zfile", ".env", ".sm", ".bkm"};
  auto dot = name.rfind('.');
  if (dot == std::string_view::npos || name.size() - dot > 6) return false;
  std::string ext(name.substr(dot));
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return std::find(kExtensions.begin(), kExtensions.end(), ext) != kExtensions.end();
}

void collectReferences(const Request& r, References& out) {
  for (const FileArgument& file : fileArguments(r.id)) {
    const std::string& name = std::get<std::string>(r.args[file.slot]);
    switch (file.role) {
      case FileRole::Shader: out.shaders.insert(name); break;
      case FileRole::Archive: out.archives.insert(name); break;
      case FileRole::TextureRead: out.textures.insert(name); break;
      case FileRole::TextureMade: out.texturesMade.insert(name); break;
    }
  }
  if (r.id == RequestId::Procedural) {
    const auto procedural = r.arg<ProceduralArgs>();
    if (procedural.subdivfunc() == "DelayedReadArchive" && !procedural.data().empty())
      out.archives.insert(procedural.data()[0]);
  }
  if (r.id == RequestId::Blobby)  // the depth maps of its repelling ground planes
    for (const std::string& name : r.arg<BlobbyArgs>().str())
      if (looksLikeTextureFile(name)) out.textures.insert(name);
  for (const Parameter& p : r.params)
    if (const StringArray* s = p.strings())
      for (const std::string& v : *s)
        if (looksLikeTextureFile(v)) out.textures.insert(v);
}

}  // namespace ribfarm::rib
