// Every shading-language source in the shared sets (../shared): it compiles, and the runtime
// runs it or names what it lacks. Skips where ../shared is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "renderer/slcomp/Preprocessor.h"
#include "renderer/slexec/LoadedShader.h"

namespace ribfarm::slexec {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> sharedShaders() {
  const fs::path shared = RIBFARM_SHARED_DIR;
  std::vector<fs::path> files;
  for (const char* set : {"sl/aqsis", "peers/pixie-2.2.6/shaders", "ribs/ribtools", "thesis/shaders"}) {
    if (!fs::exists(shared / set)) continue;
    for (const auto& e : fs::recursive_directory_iterator(shared / set))
      if (e.path().extension() == ".sl" && e.path().parent_path().filename() != "include") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Corpus, EverySharedShaderCompilesAndRunsOrSaysWhatItLacks) {
  std::vector<fs::path> files = sharedShaders();
  if (files.empty()) GTEST_SKIP() << "no shaders under " << RIBFARM_SHARED_DIR;
  size_t runs = 0;
  std::ostringstream refused;
  for (const fs::path& f : files) {
    slcomp::CompileOptions o;
    o.preprocessor.includePaths = {fs::path(RIBFARM_SHARED_DIR) / "sl/aqsis/include"};
    auto c = slcomp::compileFile(f, o);
    EXPECT_TRUE(c->ok()) << c->diagnostics.format();
    std::string text = *slcomp::readSourceFile(f), errors;
    // The runtime compiles without the include path, as the renderer does for a file the RIB
    // names: includes must be found beside the source.
    std::shared_ptr<const LoadedShader> loaded = loadShader(f.string(), text, errors);
    if (loaded) {
      ++runs;
      continue;
    }
    refused << errors;
    EXPECT_TRUE(errors.find("the runtime cannot run") != std::string::npos || errors.find("cannot find include file") != std::string::npos)
        << errors;
  }
  std::cout << "[  CORPUS  ] " << runs << " of " << files.size() << " shaders run; the others:\n" << refused.str();
}

}  // namespace
}  // namespace ribfarm::slexec
