#include "renderer/geometry/Shape.h"

namespace ribfarm::geometry {

std::unique_ptr<Shape> makeShape(const rib::Request& request, const state::Attributes& attributes,
                                 const rib::DiagnosticSink& sink, const Tessellation& tessellation) {
  using rib::PrimitiveFamily;
  switch (rib::primitiveFamily(request.id)) {
    case PrimitiveFamily::Quadric: return makeQuadric(request, attributes, sink);
    case PrimitiveFamily::Polygon: return makePolygonMesh(request, attributes, sink);
    case PrimitiveFamily::Points: return makePoints(request, attributes, sink);
    case PrimitiveFamily::Nupatch: return makeNuPatch(request, attributes, sink, tessellation);
    case PrimitiveFamily::Curves: return makeCurves(request, attributes, sink);
    case PrimitiveFamily::Subdivision: return makeSubdivisionMesh(request, attributes, sink, &tessellation);
    case PrimitiveFamily::Patch: return makePatchMesh(request, attributes, sink, tessellation);
    case PrimitiveFamily::Blobby: return makeBlobby(request, attributes, sink, tessellation);
    case PrimitiveFamily::None: break;
  }
  rib::report(sink, request, rib::ErrorCode::Unimplement, rib::Severity::Warning, "this primitive is not rendered yet; skipped");
  return nullptr;
}

}  // namespace ribfarm::geometry
