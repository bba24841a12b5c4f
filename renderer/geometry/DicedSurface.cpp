#include "renderer/geometry/DicedSurface.h"

#include <algorithm>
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

std::vector<DicedSurface::SeamCorner> seamCorners(const DicedNet& net, std::span<const uint32_t> cornerOfVertex,
                                                  std::span<const rib::FloatArray* const> values,
                                                  const std::function<uint32_t(size_t corner)>& faceOf) {
  std::vector<DicedSurface::SeamCorner> out;
  const size_t corners = net.corners.size();
  if (values.empty() || corners == 0) return out;
  auto agree = [&](size_t a, size_t b) {
    for (const rib::FloatArray* v : values) {
      const size_t comps = v->size() / corners;
      for (size_t k = 0; k < comps; ++k) {
        const float x = (*v)[a * comps + k], y = (*v)[b * comps + k];
        if (!(std::fabs(x - y) <= 1e-5f * std::fmax(1.f, std::fmax(std::fabs(x), std::fabs(y))))) return false;
      }
    }
    return true;
  };
  std::vector<DicedSurface::SeamCorner> around;  // (vertex, corner) for every corner
  around.reserve(corners);
  for (size_t c = 0; c < corners; ++c) around.push_back({net.triangles[c / 3][c % 3], uint32_t(c)});
  std::sort(around.begin(), around.end(),
            [](const auto& x, const auto& y) { return x.vertex != y.vertex ? x.vertex < y.vertex : x.corner < y.corner; });
  std::vector<uint32_t> faces, chosen;
  for (size_t first = 0; first < around.size();) {
    const uint32_t vertex = around[first].vertex;
    size_t last = first;
    while (last < around.size() && around[last].vertex == vertex) ++last;
    const uint32_t own = cornerOfVertex[vertex];
    faces.assign(1, faceOf(own));
    chosen.assign(1, own);
    for (size_t k = first; k < last; ++k) {
      const uint32_t c = around[k].corner, face = faceOf(c);
      if (std::find(faces.begin(), faces.end(), face) != faces.end()) continue;
      faces.push_back(face);
      if (std::any_of(chosen.begin(), chosen.end(), [&](uint32_t other) { return agree(c, other); })) continue;
      chosen.push_back(c);
      out.push_back({vertex, c});
    }
    first = last;
  }
  return out;
}

}  // namespace ribfarm::geometry
