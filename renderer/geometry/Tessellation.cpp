#include "renderer/geometry/Tessellation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "renderer/geometry/VectorTransforms.h"

namespace ribfarm::geometry {

Tessellation Tessellation::diced(float pixelsPerSegment) const {
  Tessellation t = *this;
  t.pixelsPerSegment_ = std::isfinite(pixelsPerSegment) ? std::clamp(pixelsPerSegment, 0.25f, 64.f) : kPixelsPerSegment;
  t.diced_ = true;
  return t;
}

std::optional<Vec3f> Tessellation::raster(Vec3f objectPoint) const {
  if (!camera_) return std::nullopt;
  Vec3f c = transformPoint(objectToWorld_ * worldToCamera_, objectPoint);
  if (!(c.z > nearZ_)) return std::nullopt;
  Vec3f r = transformPoint(cameraToRaster_, c);
  return Vec3f{r.x, r.y, c.z};
}

float Tessellation::rasterLength(std::span<const Vec3f> objectPoints) const {
  float length = 0;
  std::optional<Vec3f> last;
  for (Vec3f p : objectPoints) {
    const std::optional<Vec3f> r = raster(p);
    if (r && last) length += std::hypot(r->x - last->x, r->y - last->y);
    last = r;
  }
  return length;
}

int Tessellation::segments(std::span<const Vec3f> objectPoints, int pieces) const {
  return chosen(measuredSegments(objectPoints, pieces));
}

int Tessellation::measuredSegments(std::span<const Vec3f> objectPoints, int pieces) const {
  pieces = std::max(pieces, 1);
  const int most = diced_ ? std::max(kMinSegments, kMaxDicedSide / pieces) : kMaxSegments;
  if (!camera_ || objectPoints.empty()) return diced_ ? std::min(4 * kFixedSegments, most) : kFixedSegments;
  const state::Matrix4 toCamera = objectToWorld_ * worldToCamera_;
  float x0 = std::numeric_limits<float>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (Vec3f p : objectPoints) {
    Vec3f c = transformPoint(toCamera, p);
    if (!(c.z > nearZ_)) return most;  // at or behind the eye: as fine as allowed
    Vec3f r = transformPoint(cameraToRaster_, c);
    x0 = std::min(x0, r.x);
    x1 = std::max(x1, r.x);
    y0 = std::min(y0, r.y);
    y1 = std::max(y1, r.y);
  }
  float extent = std::max(x1 - x0, y1 - y0);
  if (!std::isfinite(extent)) return most;
  float perPiece = std::fmin(extent / (pixelsPerSegment_ * float(pieces)), float(most));
  return std::clamp(int(std::ceil(perPiece)), kMinSegments, most);
}

}  // namespace ribfarm::geometry
