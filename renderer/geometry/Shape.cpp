#include "Shape.h"

namespace ribfarm::render {

std::unique_ptr<Shape> makeShape(const rib::Request& request, const state::Attributes& attributes,
                                 const rib::DiagnosticSink& sink, const Tessellation& tessellation) {
  using rib::RequestId;
  switch (request.id) {
    case RequestId::Sphere: case RequestId::Cone: case RequestId::Cylinder: case RequestId::Hyperboloid:
    case RequestId::Paraboloid: case RequestId::Disk: case RequestId::Torus:
      return makeQuadric(request, attributes, sink);
    case RequestId::Polygon: case RequestId::GeneralPolygon: case RequestId::PointsPolygons:
    case RequestId::PointsGeneralPolygons:
      return makePolygonMesh(request, attributes, sink);
    case RequestId::Points: return makePoints(request, attributes, sink);
    case RequestId::NuPatch: return makeNuPatch(request, attributes, sink, tessellation);
    case RequestId::Curves: return makeCurves(request, attributes, sink);
    case RequestId::SubdivisionMesh: return makeSubdivisionMesh(request, attributes, sink);
    case RequestId::Patch: case RequestId::PatchMesh: return makePatchMesh(request, attributes, sink, tessellation);
    default: break;
  }
  rib::report(sink, request, rib::ErrorCode::Unimplement, rib::Severity::Warning, "this primitive is not rendered yet; skipped");
  return nullptr;
}

}  // namespace ribfarm::render
