#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <vector>

#include "renderer/sl/Noise.h"
#include "renderer/sl/NoiseLanes.h"

namespace ribfarm::sl {
namespace {

// Points that reach every branch of the one-point noise: a spread over many cells, lattice
// points and their float neighbours, negative and huge coordinates that wrap, non-finite ones,
// and counts that leave a partial vector and a partial chunk of 64.
std::vector<Vec3f> testPoints() {
  std::vector<Vec3f> p;
  for (int i = 0; i < 5003; ++i)
    p.push_back({float(std::fmod(i * 0.7548776662, 1.0) * 97 - 48), float(std::fmod(i * 0.5698402910, 1.0) * 61 - 30),
                 float(std::fmod(i * 0.3819660113, 1.0) * 7 - 3.5)});
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  for (float v : {0.f, -0.f, 1.f, -1.f, std::nextafter(1.f, 0.f), std::nextafter(-1.f, 0.f), 1e-30f, -1e-30f, 1073741823.f,
                  1073741824.f, -1073741824.f, 3e9f, -3e9f, 1e38f, -1e38f, inf, -inf, nan})
    for (float other : {0.25f, -7.5f}) {
      p.push_back({v, other, other});
      p.push_back({other, v, other});
      p.push_back({other, other, v});
    }
  return p;
}

TEST(NoiseLanes, EveryKernelGivesTheOnePointBits) {
  const std::vector<Vec3f> points = testPoints();
  int kernels = 0;
  for (NoiseKernel k : {NoiseKernel::Avx512, NoiseKernel::Avx2, NoiseKernel::Baseline}) {
    if (!noiseKernelRuns(k)) continue;
    ++kernels;
    std::vector<float> out(points.size(), -1.f);
    noiseLanesWith(k, points, out);
    for (size_t i = 0; i < points.size(); ++i)
      ASSERT_EQ(std::bit_cast<uint32_t>(out[i]), std::bit_cast<uint32_t>(noise(points[i])))
          << noiseKernelName(k) << " at point " << i << " (" << points[i].x << ", " << points[i].y << ", " << points[i].z << ")";
  }
  EXPECT_GE(kernels, 1);
}

TEST(NoiseLanes, VectorNoiseGivesTheOnePointBits) {
  const std::vector<Vec3f> points = testPoints();
  std::vector<Vec3f> out(points.size());
  noise3Lanes(points, out);
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec3f one = noise3(points[i]);
    ASSERT_EQ(std::bit_cast<uint32_t>(out[i].x), std::bit_cast<uint32_t>(one.x)) << i;
    ASSERT_EQ(std::bit_cast<uint32_t>(out[i].y), std::bit_cast<uint32_t>(one.y)) << i;
    ASSERT_EQ(std::bit_cast<uint32_t>(out[i].z), std::bit_cast<uint32_t>(one.z)) << i;
  }
}

TEST(NoiseLanes, NoPointsAndOnePoint) {
  noiseLanes({}, {});
  const Vec3f p{0.3f, -2.7f, 11.1f};
  float out = -1;
  noiseLanes(std::span(&p, 1), std::span(&out, 1));
  EXPECT_EQ(out, noise(p));
}

}  // namespace
}  // namespace ribfarm::sl
