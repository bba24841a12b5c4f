#include "renderer/geometry/PatchNet.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace ribfarm::geometry {
namespace {

// The corners a side runs from and to.
constexpr std::array<std::array<int, 2>, 4> kSideCorners{{{0, 1}, {1, 2}, {3, 2}, {0, 3}}};

// The point at `t` along side `side`, in the patch's parameters.
std::pair<float, float> sidePoint(int side, float t) {
  switch (side) {
    case 0: return {t, 0.f};
    case 1: return {1.f, t};
    case 2: return {t, 1.f};
    default: return {0.f, t};
  }
}

}  // namespace

DicedNet diceNet(std::span<const NetPatch> patches, const std::function<float(size_t, int)>& sidePixels,
                 float pixelsPerSegment, int maxSegments, size_t maxVertices, const Tessellation& tessellation) {
  const float firstPerSegment = std::fmax(pixelsPerSegment, 1e-3f), longest = float(maxSegments) * firstPerSegment;
  // The edges, each named by its corner points (smaller first), in the order patches reach them.
  std::map<std::pair<uint32_t, uint32_t>, size_t> edgeOf;
  std::vector<float> edgePixels;
  std::vector<std::array<size_t, 4>> patchEdges(patches.size());
  for (size_t p = 0; p < patches.size(); ++p)
    for (int s = 0; s < 4; ++s) {
      const uint32_t from = patches[p][size_t(kSideCorners[size_t(s)][0])], to = patches[p][size_t(kSideCorners[size_t(s)][1])];
      auto [it, added] = edgeOf.try_emplace(std::minmax(from, to), edgePixels.size());
      // An edge reaching behind the eye (infinite or NaN) counts as the longest allowed, and
      // coarsens with the others when the net is over its vertices.
      if (added) edgePixels.push_back(std::fmin(sidePixels(p, s), longest));
      patchEdges[p][size_t(s)] = it->second;
    }

  std::vector<int> segments(edgePixels.size());
  auto gridOf = [&](size_t p) {
    const auto& e = patchEdges[p];
    return std::pair{std::max(segments[e[0]], segments[e[2]]), std::max(segments[e[1]], segments[e[3]])};
  };
  for (float perSegment = firstPerSegment;; perSegment *= 1.25f) {
    for (size_t e = 0; e < edgePixels.size(); ++e)
      segments[e] = int(std::clamp(std::ceil(edgePixels[e] / perSegment), 1.f, float(maxSegments)));
    double total = 0;
    for (size_t p = 0; p < patches.size(); ++p) {
      auto [lu, lv] = gridOf(p);
      total += double(lu + 1) * double(lv + 1);
    }
    if (total <= double(maxVertices) || std::all_of(segments.begin(), segments.end(), [](int n) { return n == 1; })) break;
  }
  for (int& n : segments) n = std::clamp(tessellation.chosen(n), 1, maxSegments);

  DicedNet net;
  std::map<uint32_t, uint32_t> cornerVertex;
  std::vector<uint32_t> edgeFirst(edgePixels.size(), UINT32_MAX);  // the vertex after the smaller corner
  std::vector<uint32_t> grid;
  std::vector<DicedNet::Site> gridSites;
  for (size_t p = 0; p < patches.size(); ++p) {
    const NetPatch& c = patches[p];
    const uint32_t patch = uint32_t(p);
    auto corner = [&](int k) {
      auto [it, added] = cornerVertex.try_emplace(c[size_t(k)], uint32_t(net.vertices.size()));
      if (added) net.vertices.push_back({patch, float(k == 1 || k == 2), float(k >= 2)});
      return it->second;
    };
    for (int k = 0; k < 4; ++k) corner(k);
    for (int s = 0; s < 4; ++s) {
      const size_t e = patchEdges[p][size_t(s)];
      if (edgeFirst[e] != UINT32_MAX) continue;
      edgeFirst[e] = uint32_t(net.vertices.size());
      const bool forward = c[size_t(kSideCorners[size_t(s)][0])] < c[size_t(kSideCorners[size_t(s)][1])];
      for (int k = 1; k < segments[e]; ++k) {
        const float t = float(k) / float(segments[e]);
        auto [a, b] = sidePoint(s, forward ? t : 1 - t);
        net.vertices.push_back({patch, a, b});
      }
    }
    // The vertex and site for step `i` of `steps` along side s.
    auto onSide = [&](int s, int i, int steps) -> std::pair<uint32_t, DicedNet::Site> {
      const size_t e = patchEdges[p][size_t(s)];
      const int n = segments[e];
      const int k = (2 * i * n + steps) / (2 * steps);  // the edge vertex nearest, ties to the later
      auto [a, b] = sidePoint(s, float(k) / float(n));
      const DicedNet::Site site{patch, a, b};
      if (k == 0) return {corner(kSideCorners[size_t(s)][0]), site};
      if (k == n) return {corner(kSideCorners[size_t(s)][1]), site};
      const bool forward = c[size_t(kSideCorners[size_t(s)][0])] < c[size_t(kSideCorners[size_t(s)][1])];
      return {edgeFirst[e] + uint32_t((forward ? k : n - k) - 1), site};
    };
    auto [lu, lv] = gridOf(p);
    net.patchSegments.push_back(std::max(lu, lv));
    grid.assign(size_t(lu + 1) * size_t(lv + 1), 0);
    gridSites.assign(grid.size(), {});
    for (int j = 0; j <= lv; ++j)
      for (int i = 0; i <= lu; ++i) {
        const size_t g = size_t(j) * size_t(lu + 1) + size_t(i);
        std::pair<uint32_t, DicedNet::Site> at;
        if (j == 0) at = onSide(0, i, lu);
        else if (j == lv) at = onSide(2, i, lu);
        else if (i == 0) at = onSide(3, j, lv);
        else if (i == lu) at = onSide(1, j, lv);
        else {
          at = {uint32_t(net.vertices.size()), {patch, float(i) / float(lu), float(j) / float(lv)}};
          net.vertices.push_back(at.second);
        }
        grid[g] = at.first;
        gridSites[g] = at.second;
      }
    for (int j = 0; j < lv; ++j)
      for (int i = 0; i < lu; ++i) {
        const size_t g00 = size_t(j) * size_t(lu + 1) + size_t(i), g10 = g00 + 1, g01 = g00 + size_t(lu + 1), g11 = g01 + 1;
        for (const std::array<size_t, 3>& t : {std::array{g00, g10, g11}, std::array{g00, g11, g01}}) {
          const uint32_t v0 = grid[t[0]], v1 = grid[t[1]], v2 = grid[t[2]];
          if (v0 == v1 || v1 == v2 || v0 == v2) continue;
          net.triangles.push_back({v0, v1, v2});
          for (size_t k : t) net.corners.push_back(gridSites[k]);
        }
      }
  }
  return net;
}

}  // namespace ribfarm::geometry
