#pragma once
// The web monitor's page (server/web/static/), built into the program by EmbedStatic.cmake:
// no folder to install or find, and the page is always the one of the program serving it.
#include <span>
#include <string_view>

namespace ribfarm::web {

struct StaticFile {
  std::string_view path;  // as requested: "/", "/monitor.js"
  std::string_view type;  // its Content-Type
  std::string_view body;
};

std::span<const StaticFile> staticFiles();
const StaticFile* findStaticFile(std::string_view path);

}  // namespace ribfarm::web
