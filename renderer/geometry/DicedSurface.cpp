#include "renderer/geometry/DicedSurface.h"

#include <cmath>
#include <variant>

namespace ribfarm::geometry {

rib::Request netMesh(const DicedNet& net, const rib::SourceLocation& where) {
  rib::Request mesh;
  mesh.id = rib::RequestId::PointsPolygons;
  mesh.where = where;
  rib::IntArray nverts(net.triangles.size(), 3), verts;
  verts.reserve(3 * net.triangles.size());
  for (const auto& t : net.triangles) verts.insert(verts.end(), {int32_t(t[0]), int32_t(t[1]), int32_t(t[2])});
  mesh.args = {std::move(nverts), std::move(verts)};
  return mesh;
}

void meshNormals(const rib::Request& mesh, const std::vector<float>& P, std::vector<core::Vec3f>& N) {
  const auto* nverts = std::get_if<rib::IntArray>(&mesh.args[0]);
  const auto* verts = std::get_if<rib::IntArray>(&mesh.args[1]);
  if (!nverts || !verts) return;
  auto at = [&](int32_t i) { return core::Vec3f{P[3 * size_t(i)], P[3 * size_t(i) + 1], P[3 * size_t(i) + 2]}; };
  std::vector<core::Vec3f> sum(N.size());
  size_t first = 0;
  for (int32_t n : *nverts) {
    // Twice the face's area along its normal (about its first corner, for precision).
    core::Vec3f face;
    const core::Vec3f origin = n > 0 ? at((*verts)[first]) : core::Vec3f{};
    for (int32_t k = 1; k + 1 < n; ++k)
      face += cross(at((*verts)[first + size_t(k)]) - origin, at((*verts)[first + size_t(k + 1)]) - origin);
    for (int32_t k = 0; k < n; ++k) sum[size_t((*verts)[first + size_t(k)])] += face;
    first += size_t(n);
  }
  for (size_t i = 0; i < N.size(); ++i) {
    const float l = length(sum[i]);
    if (l > 0 && std::isfinite(l)) N[i] = sum[i] / l;
  }
}

}  // namespace ribfarm::geometry
