#pragma once
// The files a request depends on: archives it reads, shaders it binds, textures it names.
// The farm ships these with each frame to the worker that renders it.
#include <set>
#include <string>

#include "renderer/rib/Request.h"

namespace ribfarm::rib {

struct References {
  std::set<std::string> archives;
  std::set<std::string> shaders;
  std::set<std::string> textures;      // texture-like files read (shader parameters, Make* inputs)
  std::set<std::string> texturesMade;  // Make* outputs: made where the frame renders, not shipped

  void merge(const References& o);
  bool empty() const { return archives.empty() && shaders.empty() && textures.empty(); }
};

// True for a string that names an image or texture file by its extension.
bool looksLikeTextureFile(std::string_view name);

// Adds what `r` refers to. Inline archives (ArchiveBegin) are names, not files: the caller
// removes those it has seen defined, and the textures made in the same frame.
void collectReferences(const Request& r, References& out);

}  // namespace ribfarm::rib
