// True displacement of polygon meshes, subdivision meshes, blobbies and trimmed NuPatch
// (geometry/DicedPolygons.h, geometry/DicedSubdivision.h, geometry/PatchNet.h): the surfaces
// move, closed meshes stay closed, bounds are checked and no NaN reaches a pixel.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/shading/ShadingTestSupport.h"

namespace ribfarm::shading {
namespace {

using render::RenderSettings;
using testing::coverage;
using testing::orthographicScene;
using testing::pixel;

std::string shaderPath() {
  return testing::scratchShaders({
      {"meshpush", "displacement meshpush(float Km = 0.25) {\n  P += Km * normalize(N);\n  N = calculatenormal(P);\n}\n"},
      {"meshridges", "displacement meshridges(float Km = 0.1; float freq = 5) {\n"
                     "  P += Km * abs(sin((s + t) * freq * PI)) * normalize(N);\n  N = calculatenormal(P);\n}\n"},
      {"meshexplode", "displacement meshexplode(float Km = 1e30) {\n  P += Km * normalize(N);\n}\n"},
      {"meshdivide", "displacement meshdivide(float zero = 0) {\n  P += normalize(N) / zero;\n}\n"},
      {"meshlift", "displacement meshlift(float height = 0) {\n  P += height * normalize(N);\n}\n"},
  });
}

// Pixels not fully covered that have fully covered pixels on both sides, along their row or
// their column: background seen through a crack. A convex silhouette has none (its partly
// covered edge pixels have a fully covered side only).
int holes(const image::RenderedImage& im) {
  auto full = [&](int x, int y) { return pixel(im, x, y, 3) >= 0.999f; };
  auto between = [&](int x, int y, int dx, int dy) {
    bool before = false, after = false;
    for (int k = 1; k < im.width && !before; ++k) {
      const int px = x - k * dx, py = y - k * dy;
      if (px < 0 || py < 0) break;
      before = full(px, py);
    }
    for (int k = 1; k < im.width && !after; ++k) {
      const int px = x + k * dx, py = y + k * dy;
      if (px >= im.width || py >= im.height) break;
      after = full(px, py);
    }
    return before && after;
  };
  int n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) n += !full(x, y) && (between(x, y, 1, 0) || between(x, y, 0, 1));
  return n;
}

// A cube of side 2 around the origin, its faces wound outward, the vertices shared.
const std::string kCubePoints = "\"P\" [-1 -1 -1  1 -1 -1  -1 1 -1  1 1 -1  -1 -1 1  1 -1 1  -1 1 1  1 1 1]";
const std::string kCubeFaces = "[0 2 3 1  4 5 7 6  0 4 6 2  1 3 7 5  0 1 5 4  2 6 7 3]";
const std::string kCube = "PointsPolygons [4 4 4 4 4 4] " + kCubeFaces + " " + kCubePoints + "\n";

// The same cube as six polygons of their own vertices: nothing tells them their edges meet.
std::string separateFaces() {
  const float corner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {-1, 1, 1}, {1, 1, 1}};
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}};
  std::string out;
  for (const auto& f : faces) {
    out += "Polygon \"P\" [";
    for (int k : f) out += std::to_string(corner[k][0]) + " " + std::to_string(corner[k][1]) + " " + std::to_string(corner[k][2]) + " ";
    out += "]\n";
  }
  return out;
}

// The cube as a modeler exports it unwelded: one PointsPolygons whose faces each have four
// vertices of their own at the shared corners, with those vertices' normals the faces' own
// (a hard-edged cube) when `faceNormals`.
std::string unweldedCube(bool faceNormals) {
  const float corner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {-1, 1, 1}, {1, 1, 1}};
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}};
  const char* normals[6] = {"0 0 -1", "0 0 1", "-1 0 0", "1 0 0", "0 -1 0", "0 1 0"};
  std::string indices, P, N;
  for (int f = 0; f < 6; ++f)
    for (int k = 0; k < 4; ++k) {
      const float* c = corner[faces[f][k]];
      indices += std::to_string(4 * f + k) + " ";
      P += std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]) + " ";
      N += std::string(normals[f]) + " ";
    }
  return "PointsPolygons [4 4 4 4 4 4] [" + indices + "] \"P\" [" + P + "]" + (faceNormals ? " \"N\" [" + N + "]" : "") + "\n";
}

const std::string kSubdivisionCube = "SubdivisionMesh \"catmull-clark\" [4 4 4 4 4 4] " + kCubeFaces + " [] [] [] [] " + kCubePoints + "\n";
// A square pyramid: one quad and four triangles (Embree's split of faces other than quads).
const std::string kSubdivisionPyramid =
    "SubdivisionMesh \"catmull-clark\" [4 3 3 3 3] [0 1 3 2  0 4 1  1 4 3  3 4 2  2 4 0] [] [] [] [] "
    "\"P\" [-1 -1 -1  1 -1 -1  -1 -1 1  1 -1 1  0 1 0]\n";

// 100 x 100 pixels over [-2, 2]^2 (25 a unit), one-sided so that a crack shows background.
std::string meshScene(const std::string& attributes, const std::string& primitive, const std::string& turn = "") {
  return orthographicScene(100, 100, shaderPath() + "PixelSamples 4 4\n",
                           "LightSource \"distantlight\" 1 \"from\" [-1 1 -2] \"to\" [0 0 0]\n"
                           "LightSource \"ambientlight\" 2 \"intensity\" 0.2\nSurface \"matte\"\nSides 1\n" +
                               turn + attributes + primitive);
}

const std::string kTurned = "Rotate 35 1 0 0\nRotate 40 0 1 0\nScale 0.8 0.8 0.8\n";
const std::string kPush = "Attribute \"displacementbound\" \"sphere\" [0.3]\nDisplacement \"meshpush\"\n";

std::vector<std::string> warningsAbout(const std::vector<std::string>& messages, const std::string& words) {
  std::vector<std::string> found;
  for (const std::string& m : messages)
    if (m.find(words) != std::string::npos) found.push_back(m);
  return found;
}

TEST(MeshDisplacement, ACubeMeshSilhouetteGrowsByTheDisplacement) {
  std::vector<std::string> messages;
  auto plain = testing::renderOne(meshScene("", kCube));
  auto pushed = testing::renderOne(meshScene(kPush, kCube), {}, &messages);
  testing::keepRender(pushed, "displaced-cube-mesh");
  EXPECT_TRUE(warningsAbout(messages, "bump").empty()) << (messages.empty() ? "" : messages[0]);
  EXPECT_NEAR(coverage(plain), 50 * 50, 50);
  // Seen face on, the side faces' middles move out to x = +-1.25 and y = +-1.25.
  for (auto [x, y] : {std::pair{80, 50}, std::pair{19, 50}, std::pair{50, 80}, std::pair{50, 19}}) {
    EXPECT_EQ(pixel(plain, x, y, 3), 0.f) << x << "," << y;
    EXPECT_EQ(pixel(pushed, x, y, 3), 1.f) << x << "," << y;
  }
  EXPECT_EQ(pixel(pushed, 83, 50, 3), 0.f);  // x = 1.34: past the displacement
  EXPECT_GT(coverage(pushed), 1.4 * coverage(plain));
}

TEST(MeshDisplacement, ADisplacedClosedMeshHasNoCracks) {
  auto shared = testing::renderOne(meshScene(kPush, kCube, kTurned));
  testing::keepRender(shared, "displaced-cube-turned");
  EXPECT_EQ(holes(shared), 0);
  EXPECT_GT(coverage(shared), 1.2 * coverage(testing::renderOne(meshScene("", kCube, kTurned))));
  // Primitives of their own part along their edges: the check sees the background.
  auto parted = testing::renderOne(meshScene(kPush, separateFaces(), kTurned));
  EXPECT_GT(holes(parted), 20);
}

// One mesh's faces with vertices of their own at the same corners are welded for dicing and
// move along one normal there (the faces' given normals summed): no crack opens.
TEST(MeshDisplacement, AnUnweldedMeshIsDisplacedWithoutCracks) {
  const double shared = coverage(testing::renderOne(meshScene(kPush, kCube, kTurned)));
  for (bool faceNormals : {false, true}) {
    auto unwelded = testing::renderOne(meshScene(kPush, unweldedCube(faceNormals), kTurned));
    testing::keepRender(unwelded, faceNormals ? "displaced-unwelded-cube-normals" : "displaced-unwelded-cube");
    EXPECT_EQ(holes(unwelded), 0) << faceNormals;
    EXPECT_NEAR(coverage(unwelded), shared, 0.01 * shared) << faceNormals;
  }
}

// A two-sided card of back-to-back faces, each with vertices of its own, welded: its front
// still moves 0.25 towards the eye, every point of it.
TEST(MeshDisplacement, AWeldedBackToBackCardMovesItsFront) {
  const std::string card = "PointsPolygons [4 4] [0 1 2 3  4 5 6 7] \"P\" [-1 -1 0  -1 1 0  1 1 0  1 -1 0  "
                           "-1 -1 0  1 -1 0  1 1 0  -1 1 0]\n";
  std::vector<std::string> messages;
  auto flat = testing::renderOne(meshScene("", card));
  auto pushed = testing::renderOne(meshScene(kPush, card), {}, &messages);
  EXPECT_TRUE(messages.empty()) << messages.front();
  for (size_t at : {size_t(50 * 100 + 50), size_t(30 * 100 + 70), size_t(74 * 100 + 26)})
    EXPECT_NEAR(flat.depth[at] - pushed.depth[at], 0.25f, 1e-3f) << at;
  EXPECT_EQ(holes(pushed), 0);
}

// Two squares meeting along x = 0, sharing its vertices, with a facevarying height that jumps
// there from 0 to 0.5: the seam's vertices are displaced with both faces' heights and moved to
// the average, 0.25, so the surface stays closed and neither face's value wins. Micropolygons
// of about 10 pixels (ShadingRate 100) keep the ramps on either side of the seam wide.
TEST(MeshDisplacement, AFacevaryingSeamIsDisplacedByBothFacesValues) {
  const std::string squares = "PointsPolygons [4 4] [0 3 4 1  1 4 5 2] \"P\" [-1 -1 0  0 -1 0  1 -1 0  -1 1 0  0 1 0  1 1 0] "
                              "\"facevarying float height\" [0 0 0 0  0.5 0.5 0.5 0.5]\n";
  const std::string lift = "ShadingRate 100\nAttribute \"displacementbound\" \"sphere\" [0.5]\nDisplacement \"meshlift\"\n";
  auto flat = testing::renderOne(meshScene("ShadingRate 100\n", squares));
  auto lifted = testing::renderOne(meshScene(lift, squares));
  auto rise = [&](int x) { return std::fabs(lifted.depth[50 * 100 + size_t(x)] - flat.depth[50 * 100 + size_t(x)]); };
  EXPECT_NEAR(flat.depth[50 * 100 + 50], 5.f, 1e-4f);
  EXPECT_NEAR(rise(27), 0.f, 0.03f);    // x = -0.9
  EXPECT_NEAR(rise(72), 0.5f, 0.03f);   // x = 0.9
  // Half a pixel either side of the seam (x = -0.02 and 0.02), on ramps from 0.25 to 0 and 0.5.
  EXPECT_NEAR((rise(49) + rise(50)) / 2, 0.25f, 0.03f);
  EXPECT_GT(rise(49), 0.15f);
  EXPECT_LT(rise(50), 0.35f);
  EXPECT_EQ(holes(lifted), 0);
}

TEST(MeshDisplacement, SubdivisionMeshesMoveOnTheirLimitSurface) {
  for (const std::string& mesh : {kSubdivisionCube, kSubdivisionPyramid}) {
    std::vector<std::string> messages;
    auto plain = testing::renderOne(meshScene("", mesh, kTurned));
    // Not moved at all, the diced limit surface covers what Embree's own does and up to a fifth
    // more: undisplaced, Embree draws its default tessellation (2 segments an edge), inside the
    // limit surface. (With Embree at 64 segments an edge the two agree within 0.5%.)
    auto still = testing::renderOne(meshScene(kPush + "Displacement \"meshpush\" \"Km\" 0\n", mesh, kTurned), {}, &messages);
    EXPECT_TRUE(warningsAbout(messages, "bump").empty()) << (messages.empty() ? "" : messages[0]);
    ASSERT_GT(coverage(plain), 200) << mesh;
    EXPECT_GT(coverage(still), 0.99 * coverage(plain)) << mesh;
    EXPECT_LT(coverage(still), 1.25 * coverage(plain)) << mesh;
    EXPECT_EQ(holes(still), 0) << mesh;
    // Pushed out by 0.2 (0.25 scaled by 0.8): 5 pixels all round a blob of 8 to 18.
    auto pushed = testing::renderOne(meshScene(kPush, mesh, kTurned));
    testing::keepRender(pushed, mesh == kSubdivisionCube ? "displaced-subdivision-cube" : "displaced-subdivision-pyramid");
    EXPECT_GT(coverage(pushed), 1.5 * coverage(still)) << mesh;
    EXPECT_EQ(holes(pushed), 0) << mesh;
  }
}

// A lone blob's iso-surface, a sphere of radius 0.5, pushed out to 0.75: 12.5 and 18.75 pixels.
TEST(MeshDisplacement, ABlobbyIsDisplacedAsItsIsoSurfaceMesh) {
  const std::string blob = "Blobby 1 [1001 0] [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] [\"\"]\n";
  std::vector<std::string> messages;
  auto plain = testing::renderOne(meshScene("", blob));
  auto pushed = testing::renderOne(meshScene(kPush, blob), {}, &messages);
  EXPECT_TRUE(warningsAbout(messages, "bump").empty()) << (messages.empty() ? "" : messages[0]);
  const double pi = 3.14159265358979;
  EXPECT_NEAR(coverage(plain), pi * 12.5 * 12.5, 0.03 * pi * 12.5 * 12.5);
  EXPECT_NEAR(coverage(pushed), pi * 18.75 * 18.75, 0.03 * pi * 18.75 * 18.75);
  EXPECT_EQ(holes(pushed), 0);
}

// A floor running behind the eye: its edges are measured by their part in front of it, and
// the mesh is diced within its vertex budget.
TEST(MeshDisplacement, AMeshReachingBehindTheEyeIsDicedWithinItsBudget) {
  std::vector<std::string> messages;
  auto im = testing::renderOne("Format 64 48 1\nProjection \"perspective\" \"fov\" 60\n" + shaderPath() +
                                   "Translate 0 -1 0\nWorldBegin\nSurface \"matte\"\n" + kPush +
                                   "Polygon \"P\" [-20 0 -20  -20 0 20  20 0 20  20 0 -20]\nWorldEnd\n",
                               {}, &messages);
  ASSERT_EQ(im.width, 64);
  EXPECT_TRUE(warningsAbout(messages, "bump").empty()) << (messages.empty() ? "" : messages[0]);
  EXPECT_EQ(pixel(im, 32, 47, 3), 1.f);  // the floor below the horizon
  EXPECT_EQ(pixel(im, 32, 0, 3), 0.f);   // the sky above it
}

TEST(MeshDisplacement, ABoundSmallerThanTheMeshDisplacementWarns) {
  std::vector<std::string> messages;
  testing::renderOne(meshScene("Attribute \"displacementbound\" \"sphere\" [0.1]\nDisplacement \"meshpush\"\n", kCube), {}, &messages);
  auto warned = warningsAbout(messages, "displacementbound");
  ASSERT_EQ(warned.size(), 1u);
  EXPECT_NE(warned[0].find("PointsPolygons: warning: the displacement reaches 0.25 in \"object\" space"), std::string::npos)
      << warned[0];
}

TEST(MeshDisplacement, PrimitiveVariablesReachTheDisplacementShader) {
  const std::string square = "Polygon \"P\" [-1 -1 0  -1 1 0  1 1 0  1 -1 0]";
  const std::string bound = "Attribute \"displacementbound\" \"sphere\" [0.5]\nDisplacement \"meshlift\"\n";
  auto flat = testing::renderOne(meshScene(bound, square + "\n"));
  auto lifted = testing::renderOne(meshScene(bound, square + " \"vertex float height\" [0.25 0.25 0.25 0.25]\n"));
  auto tilted = testing::renderOne(meshScene(bound, square + " \"facevarying float height\" [0 0 0.5 0.5]\n"));
  const float at = flat.depth[50 * 100 + 50];
  EXPECT_NEAR(at, 5.f, 1e-4f);
  EXPECT_NEAR(std::fabs(lifted.depth[50 * 100 + 50] - at), 0.25f, 1e-3f);
  // Height 0 along x = -1, 0.5 along x = 1: a quarter at x = 0, the ends a half and none.
  EXPECT_NEAR(std::fabs(tilted.depth[50 * 100 + 50] - at), 0.25f, 0.02f);
  EXPECT_NEAR(std::fabs(tilted.depth[50 * 100 + 74] - at), 0.5f, 0.03f);
  EXPECT_NEAR(std::fabs(tilted.depth[50 * 100 + 26] - at), 0.f, 0.03f);
}

TEST(MeshDisplacement, ATrimmedNuPatchMovesAndKeepsItsHole) {
  const std::string patch = "NuPatch 2 2 [0 0 1 1] 0 1 2 2 [0 0 1 1] 0 1 \"P\" [-1 -1 0 1 -1 0 -1 1 0 1 1 0]\n";
  const std::string square = "TrimCurve [1] [2] [0 0 1 2 3 4 4] [0] [4] [5] [0.25 0.75 0.75 0.25 0.25] "
                             "[0.25 0.25 0.75 0.75 0.25] [1 1 1 1 1]\n";
  auto scene = [&](const std::string& attributes) {
    return orthographicScene(100, 100, shaderPath() + "PixelSamples 4 4\n", "Surface \"matte\"\n" + attributes + square + patch);
  };
  std::vector<std::string> messages;
  auto plain = testing::renderOne(scene(""));
  auto pushed = testing::renderOne(scene(kPush), {}, &messages);
  EXPECT_TRUE(warningsAbout(messages, "bump").empty()) << (messages.empty() ? "" : messages[0]);
  EXPECT_NEAR(coverage(plain), 0.75 * 50 * 50, 25);
  EXPECT_NEAR(coverage(pushed), coverage(plain), 0.01 * coverage(plain));
  EXPECT_EQ(pixel(pushed, 50, 50, 3), 0.f);  // the hole
  EXPECT_EQ(pixel(pushed, 30, 30, 3), 1.f);
  EXPECT_NEAR(std::fabs(pushed.depth[30 * 100 + 30] - plain.depth[30 * 100 + 30]), 0.25f, 1e-3f);
}

TEST(MeshDisplacement, ThreadsAndBucketSizesGiveIdenticalPixels) {
  const std::string rib = orthographicScene(
      64, 64, shaderPath() + "PixelSamples 2 2\n",
      "Attribute \"light\" \"shadows\" \"on\"\nLightSource \"distantlight\" 1 \"from\" [-3 1 -1] \"to\" [0 0 0]\n"
      "Surface \"plastic\"\nAttribute \"displacementbound\" \"sphere\" [0.3]\nDisplacement \"meshridges\"\n" + kTurned +
      "AttributeBegin\nTranslate -1 0 0\n" + kCube + "AttributeEnd\nAttributeBegin\nTranslate 1.2 0 0\n" + kSubdivisionPyramid +
      "AttributeEnd\nAttributeBegin\nTranslate 0 -1.4 -1\nScale 0.5 0.5 0.5\n"
      // a texture seam along x = 0, displaced with both faces' st
      "PointsPolygons [4 4] [0 3 4 1  1 4 5 2] \"P\" [-1 -1 0  0 -1 0  1 -1 0  -1 1 0  0 1 0  1 1 0] "
      "\"facevarying float[2] st\" [0 0  0 1  0.5 1  0.5 0  0 0  0 1  0.5 1  0.5 0]\nAttributeEnd\n");
  RenderSettings base;
  base.threads = 1;
  base.bucketSize = 16;
  auto reference = testing::renderOne(rib, base);
  ASSERT_EQ(reference.width, 64);
  for (int threads : {2, 4})
    for (int bucket : {7, 32}) {
      RenderSettings s;
      s.threads = threads;
      s.bucketSize = bucket;
      auto im = testing::renderOne(rib, s);
      EXPECT_EQ(im.rgba, reference.rgba) << threads << " threads, bucket " << bucket;
      EXPECT_EQ(im.depth, reference.depth) << threads << " threads, bucket " << bucket;
    }
}

TEST(MeshDisplacement, HugeAndUndefinedDisplacementLeavesFinitePixels) {
  for (const std::string& mesh : {kCube, kSubdivisionPyramid})
    for (const char* shader : {"meshexplode", "meshdivide"}) {
      std::vector<std::string> messages;
      auto im = testing::renderOne(meshScene(std::string("Displacement \"") + shader + "\"\n", mesh, kTurned), {}, &messages);
      ASSERT_EQ(im.width, 100) << shader;
      for (float v : im.rgba) ASSERT_TRUE(std::isfinite(v)) << shader;
      EXPECT_GT(coverage(im), 0) << shader;
      if (std::string(shader) == "meshexplode") EXPECT_EQ(warningsAbout(messages, "they stay undisplaced").size(), 1u);
    }
}

}  // namespace
}  // namespace ribfarm::shading
