#include "renderer/render/DisplacedSurface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "renderer/core/Color.h"
#include "renderer/geometry/DisplacementGrid.h"
#include "renderer/geometry/TessellatedSurface.h"
#include "renderer/geometry/VectorTransforms.h"
#include "renderer/render/EmbreeDevice.h"
#include "renderer/shading/ShadingContext.h"
#include "renderer/state/DisplacementBound.h"

namespace ribfarm::render {
namespace {

using core::Vec3f;
using shading::ShadingContext;
using shading::ShadingGlobals;

// Grid points shaded in one call (a chunk): a fixed number, so the batches (and random()) do
// not depend on anything but the grid.
constexpr size_t kPointsPerCall = 1024;

// The scene while it is being built: nothing to trace, nothing casting shadows.
class SceneNotBuilt final : public shading::RayTracer {
 public:
  Vec3f trace(ShadingContext&, Vec3f, Vec3f) override { return {}; }
  Vec3f transmission(ShadingContext&, Vec3f, Vec3f, float) override { return {1, 1, 1}; }
  float hitDistance(ShadingContext&, Vec3f, Vec3f, float) override { return std::numeric_limits<float>::infinity(); }
};

Vec3f at(const rib::FloatArray& values, size_t i) { return {values[3 * i], values[3 * i + 1], values[3 * i + 2]}; }
void put(rib::FloatArray& values, size_t i, Vec3f v) {
  values[3 * i] = v.x;
  values[3 * i + 1] = v.y;
  values[3 * i + 2] = v.z;
}

rib::Parameter* parameter(rib::Request& r, std::string_view name) {
  for (rib::Parameter& p : r.params)
    if (p.name == name) return &p;
  return nullptr;
}

// A vertex colour of the diced surface (three components a value), or nullptr.
const rib::Parameter* colorOf(const geometry::DicedSurface& diced, std::string_view name) {
  const rib::Parameter* p = diced.mesh.param(name);
  const size_t need = p && p->decl.storageClass == rib::StorageClass::FaceVarying ? 0 : 3 * diced.vertexCount();
  return p && p->floats() && p->decl.componentsPerElement() == 3 && (need == 0 || p->floats()->size() == need) ? p : nullptr;
}

}  // namespace

std::unique_ptr<geometry::Shape> displacedSurface(const rib::Request& request, const state::Attributes& a,
                                                  const state::Matrix4& objectToWorld, const geometry::Tessellation& tessellation,
                                                  const shading::ObjectShading& shading, const shading::FrameShading& frame,
                                                  bool flipNormals, const rib::DiagnosticSink& sink, float& objectReach) {
  objectReach = 0;
  const shading::DisplacementShader* shader = shading.shaders ? shading.shaders->displacement.get() : nullptr;
  const auto toObject = objectToWorld.inverse();
  if (!shader || !toObject) return nullptr;
  std::optional<geometry::DicedSurface> diced = geometry::diceForDisplacement(request, a, sink, tessellation, embreeDevice());
  if (!diced) return nullptr;
  rib::Request& mesh = diced->mesh;
  rib::Parameter* positions = parameter(mesh, "P");
  rib::FloatArray* P = positions ? std::get_if<rib::FloatArray>(&positions->value) : nullptr;
  const size_t vertices = diced->vertexCount();
  if (!P || P->size() != 3 * vertices) return nullptr;
  const rib::Parameter* stParam = diced->mesh.param("st");
  if (stParam && !(stParam->floats() && stParam->decl.componentsPerElement() == 2)) stParam = nullptr;
  const rib::Parameter* Cs = colorOf(*diced, "Cs");
  const rib::Parameter* Os = colorOf(*diced, "Os");
  // The primitive's other variables, for shader parameters of the same names.
  std::vector<const rib::Parameter*> variables;
  for (const rib::Parameter& p : mesh.params)
    if (p.declared && p.floats() && p.name != "P" && p.name != "st" && p.name != "Cs" && p.name != "Os") variables.push_back(&p);

  const state::DisplacementBound bound = state::displacementBound(a);
  const shading::Space shaderSpace{a.displacement.shaderToWorld, a.displacement.shaderToWorld.inverse().value_or(state::Matrix4())};
  std::optional<shading::Space> boundSpace = frame.spaces().find(bound.space, shading.object, shaderSpace);
  if (!boundSpace) {
    rib::report(sink, request, rib::ErrorCode::BadToken, rib::Severity::Warning,
                fmt::format("displacementbound coordinate system \"{}\" is unknown; \"object\" used", bound.space));
    boundSpace = shading.object;
  }

  // The undisplaced grid in world space, and its size there (how far a point may go).
  std::vector<Vec3f> world(vertices);
  Vec3f lo = geometry::transformPoint(objectToWorld, at(*P, 0)), hi = lo;
  for (size_t i = 0; i < vertices; ++i) {
    const Vec3f w = world[i] = geometry::transformPoint(objectToWorld, at(*P, i));
    lo = {std::fmin(lo.x, w.x), std::fmin(lo.y, w.y), std::fmin(lo.z, w.z)};
    hi = {std::fmax(hi.x, w.x), std::fmax(hi.y, w.y), std::fmax(hi.z, w.z)};
  }
  const float farthest = kFarthestDisplacement * std::fmax(length(hi - lo), 1e-6f);
  const Vec3f eye = geometry::transformPoint(frame.camera().toWorld, Vec3f{});

  SceneNotBuilt noScene;
  // The points shaded: each vertex, then each seam corner (a vertex again, with another face's
  // values); a vertex moves to the average of its points.
  const std::vector<geometry::DicedSurface::SeamCorner>& seams = diced->seamCorners;
  const size_t points = vertices + seams.size();
  auto vertexOf = [&](size_t point) { return point < vertices ? point : size_t(seams[point - vertices].vertex); };
  auto elementOf = [&](const rib::Parameter& p, size_t point) {
    return point < vertices ? diced->element(p, point) : geometry::DicedSurface::element(p, seams[point - vertices]);
  };
  std::vector<Vec3f> moved(points);
  // Chunks of points in parallel, each into its own points: the same result on any thread.
  const size_t chunks = (points + kPointsPerCall - 1) / kPointsPerCall;
  tbb::parallel_for(size_t(0), chunks, [&](size_t chunk) {
    const size_t first = chunk * kPointsPerCall, count = std::min(kPointsPerCall, points - first);
    std::vector<ShadingGlobals> globals(count);
    std::vector<std::vector<geometry::HitVariable>> pointVariables(variables.empty() ? 0 : count);
    std::vector<ShadingContext> contexts;
    contexts.reserve(count);  // none moves once made: the points hold pointers
    std::vector<ShadingGlobals*> batch;
    std::vector<ShadingContext*> pointContexts;
    for (size_t k = 0; k < count; ++k) {
      const size_t point = first + k, i = vertexOf(point);
      ShadingGlobals& g = globals[k];
      g.P = world[i];
      const Vec3f n = normalize(geometry::transformNormal(*toObject, diced->N[i]));
      g.N = g.Ng = flipNormals ? -n : n;
      g.E = eye;
      g.I = g.P - eye;
      g.u = diced->u[i];
      g.v = diced->v[i];
      g.s = stParam ? (*stParam->floats())[2 * elementOf(*stParam, point)] : g.u;
      g.t = stParam ? (*stParam->floats())[2 * elementOf(*stParam, point) + 1] : g.v;
      g.du = diced->du[i];
      g.dv = diced->dv[i];
      g.dPdu = geometry::transformVector(objectToWorld, diced->dPdu[i]);
      g.dPdv = geometry::transformVector(objectToWorld, diced->dPdv[i]);
      g.Cs = Cs ? at(*Cs->floats(), elementOf(*Cs, point)) : core::rgb(a.color);
      g.Os = Os ? at(*Os->floats(), elementOf(*Os, point)) : core::rgb(a.opacity);
      if (!variables.empty()) {
        for (const rib::Parameter* p : variables) {
          const size_t comps = size_t(p->decl.componentsPerElement(a.color.empty() ? 3 : int(a.color.size())));
          const size_t e = p->decl.storageClass == rib::StorageClass::Constant ? 0 : elementOf(*p, point);
          if ((e + 1) * comps > p->floats()->size()) continue;
          geometry::HitVariable& hv = pointVariables[k].emplace_back();
          hv.name = &p->name;
          hv.values.assign(p->floats()->begin() + std::ptrdiff_t(e * comps), p->floats()->begin() + std::ptrdiff_t((e + 1) * comps));
        }
        g.variables = pointVariables[k];
      }
      const core::SampleKey key{0, int32_t(point % 65536), int32_t(point / 65536), uint32_t(request.where.line)};
      contexts.emplace_back(frame, noScene, key, 0.f);
      contexts.back().setObject(&shading, g.Ng);
      batch.push_back(&g);
      pointContexts.push_back(&contexts.back());
    }
    shader->displaceBatch(batch, pointContexts);
    for (size_t k = 0; k < count; ++k) moved[first + k] = globals[k].P;
  });
  // Each vertex's points summed in their order (the vertex, then its seam corners'), so the
  // average is the same on any thread.
  std::vector<Vec3f> sum(moved.begin(), moved.begin() + std::ptrdiff_t(vertices));
  std::vector<float> shaded(vertices, 1.f);
  for (size_t j = vertices; j < points; ++j) {
    sum[vertexOf(j)] += moved[j];
    shaded[vertexOf(j)] += 1;
  }
  float measured = 0;
  size_t refused = 0;
  for (size_t i = 0; i < vertices; ++i) {
    const Vec3f to = sum[i] / shaded[i], d = to - world[i];
    const Vec3f object = geometry::transformPoint(*toObject, to);
    if (!finite(to) || !finite(object) || !(length(d) <= farthest)) {
      ++refused;
      continue;
    }
    measured = std::fmax(measured, length(geometry::transformVector(boundSpace->fromWorld, d)));
    objectReach = std::fmax(objectReach, length(object - at(*P, i)));
    put(*P, i, object);
  }
  std::vector<Vec3f> normals = diced->N;
  geometry::meshNormals(mesh, *P, normals);
  rib::FloatArray N;
  N.reserve(3 * vertices);
  for (Vec3f n : normals) N.insert(N.end(), {n.x, n.y, n.z});
  mesh.params.push_back(geometry::floatVariable("N", "vertex normal", std::move(N)));

  if (refused > 0)
    rib::report(sink, request, rib::ErrorCode::Math, rib::Severity::Warning,
                fmt::format("the displacement shader moved {} of {} points to infinity, NaN or further than {} times the "
                            "surface's size; they stay undisplaced",
                            refused, vertices, kFarthestDisplacement));
  if (measured > bound.sphere * (1 + 1e-4f) + 1e-6f)
    rib::report(sink, request, rib::ErrorCode::Limit, rib::Severity::Warning,
                fmt::format("the displacement reaches {:.4g} in \"{}\" space, past Attribute \"displacementbound\" "
                            "\"sphere\" {:.4g}; the surface is displaced by all of it",
                            measured, bound.space, bound.sphere));
  auto shape = std::make_unique<geometry::TessellatedSurface>(std::move(diced->mesh), a, sink);
  if (!shape->valid()) return nullptr;
  if (diced->trim) return std::make_unique<geometry::TrimmedSurface>(std::move(shape), std::move(diced->trim->region), diced->trim->grid);
  return shape;
}

}  // namespace ribfarm::render
