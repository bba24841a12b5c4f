#include "renderer/geometry/BlobbyMotion.h"

#include "renderer/geometry/BlobbyField.h"
#include "renderer/geometry/TessellatedSurface.h"

namespace ribfarm::geometry {

std::optional<rib::Request> carriedBlobbyMesh(const rib::Request& mesh, const rib::Request& firstRequest,
                                              const rib::Request& sample) {
  std::string error;
  const std::optional<BlobbyField> from = BlobbyField::parse(firstRequest, error);
  const std::optional<BlobbyField> to = BlobbyField::parse(sample, error);
  if (!from || !to || !from->sameProgram(*to)) return std::nullopt;
  rib::Request out = mesh;
  for (rib::Parameter& p : out.params) {
    if (p.name != "P") continue;
    auto* P = std::get_if<rib::FloatArray>(&p.value);
    if (!P) return std::nullopt;
    for (size_t i = 0; i + 2 < P->size(); i += 3) {
      const Vec3f moved = from->carried({(*P)[i], (*P)[i + 1], (*P)[i + 2]}, *to);
      (*P)[i] = moved.x;
      (*P)[i + 1] = moved.y;
      (*P)[i + 2] = moved.z;
    }
  }
  return out;
}

std::unique_ptr<Shape> carriedBlobby(const Shape& first, const rib::Request& firstRequest, const rib::Request& sample,
                                     const state::Attributes& attributes, const rib::DiagnosticSink& sink) {
  const auto* surface = dynamic_cast<const TessellatedSurface*>(&first);
  std::optional<rib::Request> mesh = surface ? carriedBlobbyMesh(surface->request(), firstRequest, sample) : std::nullopt;
  if (!mesh) return nullptr;
  auto shape = std::make_unique<TessellatedSurface>(std::move(*mesh), attributes, sink);
  if (!shape->valid()) return nullptr;
  return shape;
}

}  // namespace ribfarm::geometry
