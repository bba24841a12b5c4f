// ri_companion_check FILE: reads the RIB that companion/shapes.c wrote and checks that it
// holds exactly the requests the program made, with no reader diagnostics. Exit 0 when so.
#include <cstdio>
#include <string>
#include <vector>

#include "renderer/rib/ArgumentViews.h"
#include "renderer/rib/RibReader.h"

using namespace ribfarm::rib;

namespace {

struct Recorder : RequestHandler {
  std::vector<std::string> names;
  std::vector<Request> requests;
  void request(const Request& r) override {
    names.emplace_back(r.name());
    requests.push_back(r);
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FILE\n", argv[0]);
    return 2;
  }
  Recorder rec;
  size_t diagnostics = 0;
  RibReader reader(rec, [&](const Diagnostic& d) {
    ++diagnostics;
    std::fprintf(stderr, "%s\n", d.format().c_str());
  });
  reader.readFile(argv[1]);
  const std::vector<std::string> expected = {
      "version", "Display", "Format", "Projection", "Translate", "WorldBegin", "LightSource", "LightSource",
      "Surface", "AttributeBegin", "Color", "Translate", "Sphere", "AttributeEnd", "AttributeBegin", "Color",
      "Surface", "Polygon", "AttributeEnd", "AttributeBegin", "Translate", "Basis", "PatchMesh", "AttributeEnd",
      "WorldEnd"};
  bool ok = diagnostics == 0 && rec.names == expected;
  if (rec.names != expected) {
    std::fprintf(stderr, "requests read back:");
    for (const auto& n : rec.names) std::fprintf(stderr, " %s", n.c_str());
    std::fprintf(stderr, "\n");
  } else {
    const Parameter* p = rec.requests[17].param("P");
    const Parameter* mesh = rec.requests[22].param("P");
    ok = ok && p && p->size() == 12 && mesh && mesh->size() == 48 && rec.requests[21].arg<BasisArgs>().ubasis() == Arg("bezier");
    if (!ok) std::fprintf(stderr, "Polygon or PatchMesh positions have the wrong size\n");
  }
  return ok ? 0 : 1;
}
