#pragma once
// The check the farm suites end a job with: every file ribrender writes for the RIB is among
// the farm's, with the same pixels.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/farm/FarmHarness.h"

namespace ribfarm::test {

// Every file ribrender writes for `rib` (into `refOut`) is in `farmOut` with the same pixels,
// and there are `expectedFiles` of them.
inline void expectFramesMatchRibrender(const std::string& rib, const std::string& farmOut, const std::string& refOut,
                                       size_t expectedFiles) {
  namespace fs = std::filesystem;
  ASSERT_TRUE(renderWithRibrender(rib, refOut));
  size_t compared = 0;
  for (const auto& e : fs::directory_iterator(refOut)) {
    const std::string name = e.path().filename().string();
    SCOPED_TRACE(name);
    ASSERT_TRUE(fs::exists(farmOut + "/" + name));
    EXPECT_EQ(samePixels(e.path().string(), farmOut + "/" + name), "");
    ++compared;
  }
  EXPECT_EQ(compared, expectedFiles);
}

}  // namespace ribfarm::test
