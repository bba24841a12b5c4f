#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "renderer/slcomp/CompiledShader.h"
#include "renderer/slcomp/ShaderInterface.h"
#include "tests/slcomp/CompileHelpers.h"

namespace ribfarm::slcomp {
namespace {

using testing::compileText;

const char* const kShader =
    "#define HALF 0.5\n"
    "surface painted(float Ka = 1, Kd = HALF; color tint = color \"rgb\" (1, 0.5, 0.25);\n"
    "                string map = \"\"; varying point origin = point \"shader\" (0, 0, 0))\n"
    "{\n"
    "  Oi = Os;\n"
    "  Ci = Os * tint * (Ka * ambient() + Kd * diffuse(faceforward(normalize(N), I))) + 0 * (P - origin) + 0 * float texture(map);\n"
    "}\n";

TEST(CompiledShader, RoundTripsWithTheSameInterfaceAndLocations) {
  auto c = compileText(kShader);
  ASSERT_TRUE(c->ok()) << c->diagnostics.format();
  std::string text = compiledText(*c);
  ASSERT_TRUE(isCompiledText(text));
  EXPECT_FALSE(compiledTextProblem(text));
  auto again = compileSource("painted.rso", text, {});
  ASSERT_TRUE(again->ok()) << again->diagnostics.format();
  EXPECT_EQ(formatInfo(describe(again->unit.shaders[0])), formatInfo(describe(c->unit.shaders[0])));
  // The same text compiled twice gives the same hash; the hash names the contents.
  EXPECT_EQ(compiledHash(compiledText(*again)), compiledHash(text));
  EXPECT_EQ(compiledHash(text).size(), 64u);
}

TEST(CompiledShader, ChangedOrForeignTextIsRefused) {
  auto c = compileText(kShader);
  std::string text = compiledText(*c);
  std::string changed = text;
  changed[changed.size() - 3] = 'X';
  EXPECT_EQ(compiledTextProblem(changed).value_or(""), "its contents do not match its hash (the file was changed or cut short)");
  std::string future = text;
  future.replace(future.find(" 1\n"), 3, " 99\n");
  EXPECT_NE(compiledTextProblem(future).value_or("").find("compiled for format 99"), std::string::npos);
  auto refused = compileSource("x.rso", changed, {});
  EXPECT_FALSE(refused->ok());
}

TEST(CompiledShader, InfoListsTypesStorageAndDefaults) {
  auto c = compileText(kShader);
  ASSERT_TRUE(c->ok());
  EXPECT_EQ(formatInfo(describe(c->unit.shaders[0])),
            "surface \"painted\"\n"
            "    \"Ka\" \"parameter uniform float\"\n\t\tDefault value: 1\n"
            "    \"Kd\" \"parameter uniform float\"\n\t\tDefault value: 0.5\n"
            "    \"tint\" \"parameter uniform color\"\n\t\tDefault value: \"rgb\" [1 0.5 0.25]\n"
            "    \"map\" \"parameter uniform string\"\n\t\tDefault value: \"\"\n"
            "    \"origin\" \"parameter varying point\"\n\t\tDefault value: \"shader\" [0 0 0]\n");
}

// The command line, as a user runs it: errors with file, line and column, exit 1; output
// written as NAME.rso; --info reading the compiled file.
TEST(Ribslc, CompilesWritesAndDescribes) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("ribslc-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "painted.sl") << kShader;
  std::ofstream(dir / "broken.sl") << "surface broken() {\n  Ci = 1 +;\n}\n";
  auto run = [&](const std::string& args) {
    std::string command = std::string(RIBSLC) + " " + args + " > " + (dir / "out.txt").string() + " 2>&1";
    int status = std::system(command.c_str());
    std::ifstream in(dir / "out.txt");
    std::string out((std::istreambuf_iterator<char>(in)), {});
    return std::pair{WEXITSTATUS(status), out};
  };
  auto [ok, okOut] = run("-o " + dir.string() + " " + (dir / "painted.sl").string());
  EXPECT_EQ(ok, 0) << okOut;
  EXPECT_TRUE(fs::exists(dir / "painted.rso"));
  auto [info, infoOut] = run("--info " + (dir / "painted.rso").string());
  EXPECT_EQ(info, 0);
  EXPECT_NE(infoOut.find("\"Kd\" \"parameter uniform float\""), std::string::npos) << infoOut;
  auto [bad, badOut] = run("-o " + dir.string() + " " + (dir / "broken.sl").string());
  EXPECT_EQ(bad, 1);
  EXPECT_NE(badOut.find("broken.sl:2:11: error: expected an expression, found ';'"), std::string::npos) << badOut;
  EXPECT_FALSE(fs::exists(dir / "broken.rso"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ribfarm::slcomp
