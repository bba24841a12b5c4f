#include "renderer/rib/PrimitiveCounts.h"

#include <algorithm>
#include <numeric>

#include "renderer/rib/ArgumentViews.h"

namespace ribfarm::rib {
namespace {

size_t sum(const IntArray& v) {
  size_t s = 0;
  for (int32_t x : v) s += size_t(std::max(x, 0));
  return s;
}

bool anyNegative(const IntArray& v) {
  return std::any_of(v.begin(), v.end(), [](int32_t x) { return x < 0; });
}

// Vertices referenced by an index array: the largest index plus one.
size_t referencedVertices(const IntArray& indices) {
  if (indices.empty()) return 0;
  return size_t(*std::max_element(indices.begin(), indices.end())) + 1;
}

std::optional<size_t> verticesFromPositions(const Request& r) {
  if (const Parameter* p = r.param("P")) return p->size() / 3;
  if (const Parameter* p = r.param("Pw")) return p->size() / 4;
  if (const Parameter* p = r.param("Pz")) return p->size();
  return std::nullopt;
}

// Patches and varying values along one direction of a bicubic patch mesh or curve.
struct Cut {
  size_t patches;
  size_t varying;
};

std::optional<Cut> cubicCut(size_t n, int step, bool periodic) {
  if (step <= 0) return std::nullopt;
  if (periodic) {
    if (n % size_t(step) != 0) return std::nullopt;
    return Cut{n / size_t(step), n / size_t(step)};
  }
  if (n < 4 || (n - 4) % size_t(step) != 0) return std::nullopt;
  size_t patches = (n - 4) / size_t(step) + 1;
  return Cut{patches, patches + 1};
}

}  // namespace

size_t PrimitiveCounts::of(StorageClass c) const {
  switch (c) {
    case StorageClass::Constant: return 1;
    case StorageClass::Uniform: return uniform;
    case StorageClass::Varying: return varying;
    case StorageClass::Vertex: return vertex;
    case StorageClass::FaceVarying:
    case StorageClass::FaceVertex: return faceVarying;
  }
  return 1;
}

size_t expectedValueCount(const Declaration& d, const PrimitiveCounts& counts, int colorComponents) {
  return counts.of(d.storageClass) * size_t(d.componentsPerElement(colorComponents));
}

std::optional<PrimitiveCounts> primitiveCounts(const Request& r, BasisSteps steps, std::string* why,
                                               std::optional<size_t> vertexCount) {
  auto fail = [&](std::string text) -> std::optional<PrimitiveCounts> {
    if (why) *why = std::move(text);
    return std::nullopt;
  };
  PrimitiveCounts c;
  if (primitiveFamily(r.id) == PrimitiveFamily::Quadric) {
    c.varying = c.vertex = c.faceVarying = 4;
    return c;
  }
  // The faces, their vertex counts and the vertex indices of a mesh.
  auto mesh = [&](const IntArray& faces, const IntArray& nverts, const IntArray& verts, bool general) -> std::optional<PrimitiveCounts> {
    if (anyNegative(faces) || anyNegative(nverts) || anyNegative(verts)) return fail("negative count or vertex index");
    if (general && sum(faces) != nverts.size())
      return fail("nloops adds up to " + std::to_string(sum(faces)) + " loops but nverts has " + std::to_string(nverts.size()));
    if (sum(nverts) != verts.size())
      return fail("nverts adds up to " + std::to_string(sum(nverts)) + " vertices but the index array has " + std::to_string(verts.size()));
    c.uniform = faces.size();
    c.varying = c.vertex = referencedVertices(verts);
    c.faceVarying = verts.size();
    return c;
  };
  switch (r.id) {
    case RequestId::Polygon:
    case RequestId::Points: {
      auto n = vertexCount ? vertexCount : verticesFromPositions(r);
      if (!n) return fail("no \"P\", \"Pw\" or \"Pz\" to give the vertices");
      c.varying = c.vertex = c.faceVarying = *n;
      return c;
    }
    case RequestId::GeneralPolygon: {
      const IntArray& nverts = r.arg<GeneralPolygonArgs>().nvertices();
      if (anyNegative(nverts)) return fail("negative vertex count");
      c.varying = c.vertex = c.faceVarying = sum(nverts);
      return c;
    }
    case RequestId::PointsPolygons: {
      const auto p = r.arg<PointsPolygonsArgs>();
      return mesh(p.nvertices(), p.nvertices(), p.vertices(), false);
    }
    case RequestId::PointsGeneralPolygons: {
      const auto p = r.arg<PointsGeneralPolygonsArgs>();
      return mesh(p.nloops(), p.nvertices(), p.vertices(), true);
    }
    case RequestId::SubdivisionMesh: {
      const auto s = r.arg<SubdivisionMeshArgs>();
      return mesh(s.nvertices(), s.nvertices(), s.vertices(), false);
    }
    case RequestId::Patch: {
      const std::string& type = r.arg<PatchArgs>().type();
      if (type == "bilinear") c.vertex = 4;
      else if (type == "bicubic") c.vertex = 16;
      else return fail("patch type must be \"bilinear\" or \"bicubic\", not \"" + type + "\"");
      c.varying = c.faceVarying = 4;
      return c;
    }
    case RequestId::PatchMesh: {
      const auto m = r.arg<PatchMeshArgs>();
      const std::string& type = m.type();
      int nu = m.nu(), nv = m.nv();
      const std::string &uwrap = m.uwrap(), &vwrap = m.vwrap();
      for (const auto* w : {&uwrap, &vwrap})
        if (*w != "periodic" && *w != "nonperiodic") return fail("wrap mode must be \"periodic\" or \"nonperiodic\", not \"" + *w + "\"");
      if (nu < 1 || nv < 1) return fail("nu and nv must be positive");
      bool up = uwrap == "periodic", vp = vwrap == "periodic";
      Cut cu, cv;
      if (type == "bilinear") {
        if ((!up && nu < 2) || (!vp && nv < 2)) return fail("a nonperiodic bilinear mesh needs at least 2 vertices in each direction");
        cu = {up ? size_t(nu) : size_t(nu - 1), size_t(nu)};
        cv = {vp ? size_t(nv) : size_t(nv - 1), size_t(nv)};
      } else if (type == "bicubic") {
        auto u = cubicCut(size_t(nu), steps.u, up);
        auto v = cubicCut(size_t(nv), steps.v, vp);
        if (!u || !v) return fail("nu=" + std::to_string(nu) + ", nv=" + std::to_string(nv) + " do not fit the basis steps " + std::to_string(steps.u) + ", " + std::to_string(steps.v));
        cu = *u;
        cv = *v;
      } else {
        return fail("patch type must be \"bilinear\" or \"bicubic\", not \"" + type + "\"");
      }
      c.uniform = cu.patches * cv.patches;
      c.varying = c.faceVarying = cu.varying * cv.varying;
      c.vertex = size_t(nu) * size_t(nv);
      return c;
    }
    case RequestId::NuPatch: {
      const auto p = r.arg<NuPatchArgs>();
      int nu = p.nu(), uorder = p.uorder(), nv = p.nv(), vorder = p.vorder();
      if (uorder < 1 || vorder < 1 || nu < uorder || nv < vorder) return fail("needs order >= 1 and at least order control points in each direction");
      if (p.uknot().size() != size_t(nu + uorder)) return fail("uknot needs nu+uorder = " + std::to_string(nu + uorder) + " values, got " + std::to_string(p.uknot().size()));
      if (p.vknot().size() != size_t(nv + vorder)) return fail("vknot needs nv+vorder = " + std::to_string(nv + vorder) + " values, got " + std::to_string(p.vknot().size()));
      c.uniform = size_t(nu - uorder + 1) * size_t(nv - vorder + 1);
      c.varying = c.faceVarying = size_t(nu - uorder + 2) * size_t(nv - vorder + 2);
      c.vertex = size_t(nu) * size_t(nv);
      return c;
    }
    case RequestId::Curves: {
      const auto curves = r.arg<CurvesArgs>();
      const std::string& type = curves.type();
      const IntArray& nverts = curves.nvertices();
      const std::string& wrap = curves.wrap();
      if (wrap != "periodic" && wrap != "nonperiodic") return fail("wrap mode must be \"periodic\" or \"nonperiodic\", not \"" + wrap + "\"");
      if (anyNegative(nverts)) return fail("negative vertex count");
      bool periodic = wrap == "periodic";
      c.uniform = nverts.size();
      c.vertex = sum(nverts);
      if (type == "linear") {
        c.varying = c.vertex;
      } else if (type == "cubic") {
        c.varying = 0;
        for (int32_t n : nverts) {
          auto cut = cubicCut(size_t(n), steps.v, periodic);
          if (!cut) return fail("a cubic curve of " + std::to_string(n) + " vertices does not fit the basis step " + std::to_string(steps.v));
          c.varying += cut->varying;
        }
      } else {
        return fail("curve type must be \"linear\" or \"cubic\", not \"" + type + "\"");
      }
      c.faceVarying = c.varying;
      return c;
    }
    case RequestId::Blobby: {
      int n = r.arg<BlobbyArgs>().nleaf();
      if (n < 0) return fail("negative leaf count");
      c.varying = c.vertex = c.faceVarying = size_t(n);
      return c;
    }
    default:
      return c;
  }
}

}  // namespace ribfarm::rib
