#include <gtest/gtest.h>

#include "tests/slcomp/CompileHelpers.h"

namespace ribfarm::slcomp {
namespace {

using testing::compileText;
using testing::messages;

TEST(Parser, ReadsEveryShaderTypeAndItsParameters) {
  auto c = compileText(
      "light L(float intensity = 1; color lightcolor = 1; point from = point \"shader\" (0, 0, 0);)\n"
      "{ illuminate(from) { Cl = intensity * lightcolor / (L . L); } }\n");
  ASSERT_TRUE(c->ok()) << c->diagnostics.format();
  ASSERT_EQ(c->unit.shaders.size(), 1u);
  const ShaderDefinition& s = c->unit.shaders[0];
  EXPECT_EQ(s.type, ShaderType::Light);
  ASSERT_EQ(s.parameters.size(), 3u);
  EXPECT_EQ(s.parameters[2].name, "from");
  EXPECT_EQ(s.parameters[2].type.basic, BasicType::Point);
  for (const char* type : {"surface", "displacement", "volume", "imager"}) {
    auto d = compileText(std::string(type) + " x() {}");
    EXPECT_TRUE(d->ok()) << type << ": " << d->diagnostics.format();
  }
}

TEST(Parser, EveryErrorOfOneFileInOnePass) {
  auto c = compileText(
      "surface s(float Kd = 1)\n"
      "{\n"
      "  float a = (1 + ;\n"         // line 3: expression missing
      "  color q = (1, 2);\n"        // line 4: a tuple of two
      "  if (a > 1 {\n"              // line 5: ')' missing
      "    Ci = 1;\n"
      "  }\n"
      "  Ci = Kd * 2 2;\n"           // line 8: ';' missing
      "}\n");
  std::vector<std::string> m = messages(*c);
  ASSERT_GE(m.size(), 4u) << c->diagnostics.format();
  EXPECT_EQ(m[0], "test.sl:3:18: error: expected an expression, found ';'");
  EXPECT_EQ(m[1], "test.sl:4:13: error: a tuple has 3 values (a triple) or 16 (a matrix), not 2");
  EXPECT_EQ(m[2], "test.sl:5:13: error: expected ')' to close if's condition, found '{'");
  EXPECT_EQ(m[3], "test.sl:8:15: error: expected ';' after the expression, found '2'");
}

TEST(Parser, StatementsOfTheLanguage) {
  auto c = compileText(
      "float twice(float x) { return 2 * x; }\n"
      "surface s(output varying float o = 0; float n[3] = {1, 2, 3})\n"
      "{\n"
      "  uniform float i;\n"
      "  for (i = 0; i < 3; i += 1) { if (i == 1) continue; o += n[i]; }\n"
      "  while (o > 10) { o -= 1; if (o < 0) break; }\n"
      "  float f = twice(o) > 1 ? 1 : 0;\n"
      "  color c = color \"hsv\" (0.5, 1, 1);\n"
      "  illuminance(\"-specular\", P, N, PI / 2) { Ci += Cl * f; }\n"
      "  Oi = c;\n"
      "}\n");
  EXPECT_TRUE(c->ok()) << c->diagnostics.format();
}

TEST(Parser, DeepNestingIsRefusedNotRecursedInto) {
  std::string deep = "surface s() { float a = " + std::string(5000, '(') + "1" + std::string(5000, ')') + "; }";
  auto c = compileText(deep);
  ASSERT_FALSE(c->ok());
  EXPECT_NE(c->diagnostics.format().find("nested deeper than 256 levels"), std::string::npos) << c->diagnostics.format();
}

TEST(Parser, CommentsThatNeverCloseAndStrayBytes) {
  auto c = compileText("surface s() { /* open\n");
  EXPECT_NE(c->diagnostics.format().find("test.sl:1:15: error: this comment is never closed"), std::string::npos)
      << c->diagnostics.format();
  auto b = compileText(std::string("surface s() { Ci = 1 \x01; }"));
  EXPECT_NE(b->diagnostics.format().find("unexpected byte 0x01"), std::string::npos) << b->diagnostics.format();
}

}  // namespace
}  // namespace ribfarm::slcomp
