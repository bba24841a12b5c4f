#include <gtest/gtest.h>

#include "renderer/state/Transform.h"
#include "tests/state/StateHarness.h"

namespace ribfarm::state {
namespace {

using testing::StateRun;

void expectPoint(const Point3& got, double x, double y, double z) {
  EXPECT_NEAR(got.x, x, 1e-9);
  EXPECT_NEAR(got.y, y, 1e-9);
  EXPECT_NEAR(got.z, z, 1e-9);
}

TEST(Matrix4, RowVectorsApplyTheLeftMatrixFirst) {
  Matrix4 m = scaleMatrix(2, 2, 2) * translateMatrix(1, 2, 3);
  expectPoint(m.transformPoint({1, 0, 0}), 3, 2, 3);
  Matrix4 n = translateMatrix(1, 2, 3) * scaleMatrix(2, 2, 2);
  expectPoint(n.transformPoint({1, 0, 0}), 4, 4, 6);
}

TEST(Matrix4, RotateTakesXToYAboutZ) {
  expectPoint(rotateMatrix(90, 0, 0, 1).transformPoint({1, 0, 0}), 0, 1, 0);
  expectPoint(rotateMatrix(90, 1, 0, 0).transformPoint({0, 1, 0}), 0, 0, 1);
  expectPoint(rotateMatrix(120, 1, 1, 1).transformPoint({1, 0, 0}), 0, 1, 0);
}

TEST(Matrix4, InverseUndoes) {
  Matrix4 m = rotateMatrix(30, 1, 2, 3) * translateMatrix(4, -5, 6) * scaleMatrix(2, 3, 4);
  auto inv = m.inverse();
  ASSERT_TRUE(inv);
  expectPoint(inv->transformPoint(m.transformPoint({0.5, 7, -2})), 0.5, 7, -2);
  EXPECT_FALSE(scaleMatrix(1, 0, 1).inverse());
}

TEST(Matrix4, SkewTurnsTheFirstVectorTowardTheSecond) {
  auto m = skewMatrix(45, 0, 1, 0, 1, 0, 0);
  ASSERT_TRUE(m);
  expectPoint(m->transformPoint({0, 1, 0}), 1, 1, 0);
  expectPoint(m->transformPoint({1, 0, 0}), 1, 0, 0);  // along the shear direction: unmoved
  EXPECT_FALSE(skewMatrix(90, 0, 1, 0, 1, 0, 0));     // would reach the second vector
}

TEST(Matrix4, PerspectiveProjectsOntoZOne) {
  expectPoint(perspectiveMatrix(90).transformPoint({1, 1, 2}), 0.5, 0.5, 0.5);
}

TEST(TransformRequests, ConcatenationPremultipliesTheCurrentTransform) {
  StateRun run;
  run.read(R"(
WorldBegin
Translate 1 2 3
Scale 2 2 2
Sphere 1 -1 1 360
Rotate 90 0 0 1
Disk 0 1 360
ConcatTransform [1 0 0 0  0 1 0 0  0 0 1 0  10 0 0 1]
Cone 1 1 360
Identity
Translate 0 0 1
Torus 1 0.5 0 360 360
Transform [2 0 0 0  0 2 0 0  0 0 2 0  0 0 0 1]
Cylinder 1 0 1 360
WorldEnd
)");
  ASSERT_TRUE(run.errors().empty()) << run.errors().front();
  const auto& prims = run.frame().primitives;
  ASSERT_EQ(prims.size(), 5u);
  expectPoint(prims[0].objectToWorld.first().transformPoint({1, 0, 0}), 3, 2, 3);
  expectPoint(prims[1].objectToWorld.first().transformPoint({1, 0, 0}), 1, 4, 3);  // rotated first, then scaled, moved
  expectPoint(prims[2].objectToWorld.first().transformPoint({0, 0, 0}), 1, 22, 3);
  expectPoint(prims[3].objectToWorld.first().transformPoint({0, 0, 0}), 0, 0, 1);
  expectPoint(prims[4].objectToWorld.first().transformPoint({1, 1, 1}), 2, 2, 2);
}

TEST(TransformRequests, TransformBeginEndRestoresOnlyTheTransform) {
  StateRun run;
  run.read(R"(
WorldBegin
TransformBegin
Translate 5 0 0
Color [1 0 0]
TransformEnd
Sphere 1 -1 1 360
WorldEnd
)");
  const Primitive& p = run.frame().primitives.at(0);
  EXPECT_TRUE(p.objectToWorld.first().isIdentity());
  EXPECT_EQ(p.attributes->color, (std::vector<float>{1, 0, 0}));
}

TEST(TransformRequests, CameraTransformIsFixedAtWorldBegin) {
  StateRun run;
  run.read(R"(
Format 200 100 1
Projection "perspective" "fov" [90]
Translate 0 0 5
WorldBegin
CoordSysTransform "camera"
Sphere 1 -1 1 360
CoordSysTransform "raster"
Disk 0 1 360
WorldEnd
)");
  ASSERT_TRUE(run.errors().empty()) << run.errors().front();
  const FrameScene& f = run.frame();
  expectPoint(f.worldToCamera.first().transformPoint({0, 0, 0}), 0, 0, 5);
  // The camera's origin in world space: 5 units behind the world origin.
  expectPoint(f.primitives[0].objectToWorld.first().transformPoint({0, 0, 0}), 0, 0, -5);
  Matrix4 toRaster = f.screen.cameraToRaster();
  expectPoint(toRaster.transformPoint({0, 0, 1}), 100, 50, toRaster.transformPoint({0, 0, 1}).z);
  Point3 corner = toRaster.transformPoint({2, 1, 1});  // x/z at the aspect, y/z at the top
  EXPECT_NEAR(corner.x, 200, 1e-6);
  EXPECT_NEAR(corner.y, 0, 1e-6);
  // raster space to world, then world to camera to raster again: the identity.
  Matrix4 roundTrip = f.primitives[1].objectToWorld.first() * f.worldToCamera.first() * toRaster;
  expectPoint(roundTrip.transformPoint({30, 40, 0.5}), 30, 40, 0.5);
  EXPECT_TRUE(f.coordinateSystems.at("raster") == f.primitives[1].objectToWorld);
}

TEST(TransformRequests, NamedCoordinateSystems) {
  StateRun run;
  run.read(R"(
Translate 0 0 10
CoordinateSystem "beforeWorld"
WorldBegin
Translate 1 0 0
CoordinateSystem "one"
AttributeBegin
Translate 0 1 0
ScopedCoordinateSystem "scoped"
AttributeEnd
Identity
CoordSysTransform "one"
Sphere 1 -1 1 360
CoordSysTransform "beforeWorld"
Sphere 1 -1 1 360
CoordSysTransform "scoped"
WorldEnd
)");
  const FrameScene& f = run.frame();
  expectPoint(f.primitives.at(0).objectToWorld.first().transformPoint({0, 0, 0}), 1, 0, 0);
  // Saved before WorldBegin with the camera transform itself current: the world's origin.
  expectPoint(f.primitives.at(1).objectToWorld.first().transformPoint({0, 0, 0}), 0, 0, 0);
  EXPECT_TRUE(f.coordinateSystems.count("one"));
  EXPECT_FALSE(f.coordinateSystems.count("scoped"));
  auto unknown = run.withCode(rib::ErrorCode::BadHandle);
  ASSERT_EQ(unknown.size(), 1u);
  EXPECT_EQ(unknown[0], "test.rib:16: CoordSysTransform: unknown coordinate system \"scoped\"");
}

TEST(TransformRequests, SkewAndPerspectiveRequests) {
  StateRun run;
  run.read(R"(
WorldBegin
Skew 45 0 1 0 1 0 0
Sphere 1 -1 1 360
Identity
Skew 90 0 1 0 1 0 0
WorldEnd
)");
  expectPoint(run.frame().primitives.at(0).objectToWorld.first().transformPoint({0, 1, 0}), 1, 1, 0);
  ASSERT_EQ(run.withCode(rib::ErrorCode::Range).size(), 1u);
}

}  // namespace
}  // namespace ribfarm::state
