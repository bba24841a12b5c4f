#pragma once
// Checks any render test makes of its pictures: finite pixels, and the same pixels whatever
// the thread count and bucket size.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/support/render/InMemoryRender.h"

namespace ribfarm::render::testing {

inline bool allFinite(const image::RenderedImage& im) {
  for (float v : im.rgba)
    if (!std::isfinite(v)) return false;
  for (float v : im.depth)
    if (!std::isfinite(v) && !(v > 0)) return false;  // empty pixels are +infinity deep
  return true;
}

// `rib` rendered with 2 and 4 threads and buckets of 7 and 32 pixels gives the pixels and
// depths of 1 thread with 16-pixel buckets; the one-thread render comes back for more checks.
inline image::RenderedImage expectSameForAnyThreadsAndBuckets(const std::string& rib) {
  RenderSettings base;
  base.threads = 1;
  base.bucketSize = 16;
  auto reference = renderOne(rib, base);
  for (int threads : {2, 4})
    for (int bucket : {7, 32}) {
      RenderSettings s;
      s.threads = threads;
      s.bucketSize = bucket;
      auto im = renderOne(rib, s);
      EXPECT_EQ(im.rgba, reference.rgba) << threads << " threads, bucket " << bucket;
      EXPECT_EQ(im.depth, reference.depth) << threads << " threads, bucket " << bucket;
    }
  return reference;
}

}  // namespace ribfarm::render::testing
