#include <gtest/gtest.h>

#include "renderer/state/ConditionalExpression.h"
#include "tests/state/StateHarness.h"

namespace ribfarm::state {
namespace {

using testing::StateRun;

ConditionResult eval(std::string_view expr) {
  return evaluateCondition(expr, [](std::string_view name) -> std::optional<ExpressionValue> {
    if (name == "Frame") return 12.0;
    if (name == "shot" || name == "user:shot") return std::string("sq010_a02");
    return std::nullopt;
  });
}

TEST(ConditionalExpression, ComparisonsLogicAndMatching) {
  EXPECT_TRUE(eval("$Frame == 12").value);
  EXPECT_FALSE(eval("$Frame != 12").value);
  EXPECT_TRUE(eval("$Frame >= 12 && $Frame < 13").value);
  EXPECT_TRUE(eval("$Frame > 20 || $Frame <= 12").value);
  EXPECT_TRUE(eval("!($Frame > 20)").value);
  EXPECT_TRUE(eval("$shot == 'sq010_a02'").value);
  EXPECT_TRUE(eval("$user:shot == \"sq010_a02\"").value);
  EXPECT_TRUE(eval("$shot =~ 'a0[0-9]$'").value);
  EXPECT_FALSE(eval("$shot =~ '^a0'").value);
  EXPECT_TRUE(eval("'abc' < 'abd'").value);
  EXPECT_TRUE(eval("'12' == 12.0").value);     // a number against a numeric string: numbers
  EXPECT_TRUE(eval("$undefined == ''").value);  // unknown variables read as empty
  EXPECT_TRUE(eval("1").value);
  EXPECT_FALSE(eval("0").value);
  EXPECT_TRUE(eval("${Frame} == 12").value);
}

TEST(ConditionalExpression, MalformedExpressionsAreErrorsAndFalse) {
  for (std::string_view bad : {"$Frame ==", "($Frame == 1", "'open", "$Frame = 1", "== 3", "$", "$shot =~ '('"}) {
    ConditionResult r = eval(bad);
    EXPECT_FALSE(r.value) << bad;
    EXPECT_FALSE(r.error.empty()) << bad;
  }
}

TEST(Conditionals, BranchesFollowFrameAndUserOptions) {
  StateRun run;
  std::string frameBody = R"(WorldBegin
IfBegin "$Frame == 1"
Sphere 1 -1 1 360
ElseIf "$Frame == 2"
Cone 1 1 360
Else
Disk 0 1 360
IfEnd
IfBegin "$shot =~ 'a0[0-9]' && $user:take >= 3"
Torus 1 0.5 0 360 360
IfEnd
IfBegin "0"
IfBegin "1"
Cylinder 1 0 1 360
IfEnd
Else
Paraboloid 1 0 1 360
IfEnd
WorldEnd
)";
  run.read("Option \"user\" \"string shot\" [\"a01\"] \"float take\" [3]\nFrameBegin 1\n" + frameBody +
           "FrameEnd\nFrameBegin 2\n" + frameBody + "FrameEnd\nFrameBegin 3\nOption \"user\" \"float take\" [2]\n" +
           frameBody + "FrameEnd\n");
  ASSERT_TRUE(run.errors().empty()) << run.errors().front();
  ASSERT_EQ(run.frames.size(), 3u);
  auto ids = [&](size_t frame) {
    std::vector<rib::RequestId> out;
    for (const Primitive& p : run.frame(frame).primitives) out.push_back(p.request.id);
    return out;
  };
  using rib::RequestId;
  EXPECT_EQ(ids(0), (std::vector{RequestId::Sphere, RequestId::Torus, RequestId::Paraboloid}));
  EXPECT_EQ(ids(1), (std::vector{RequestId::Cone, RequestId::Torus, RequestId::Paraboloid}));
  EXPECT_EQ(ids(2), (std::vector{RequestId::Disk, RequestId::Paraboloid}));
}

TEST(Conditionals, BadExpressionsAndStructureErrors) {
  StateRun run;
  run.read(R"(WorldBegin
IfBegin "$Frame =="
Sphere 1 -1 1 360
Else
Cone 1 1 360
Else
ElseIf "1"
IfEnd
IfEnd
Else
WorldEnd
)");
  EXPECT_EQ(run.errors(), (std::vector<std::string>{
                              "test.rib:2: IfBegin: bad expression \"$Frame ==\": expression ends where a value was expected",
                              "test.rib:6: Else: Else after Else (IfBegin at line 2)",
                              "test.rib:7: ElseIf: ElseIf after Else (IfBegin at line 2)",
                              "test.rib:9: IfEnd: IfEnd without IfBegin",
                              "test.rib:10: Else: Else without IfBegin",
                          }));
  ASSERT_EQ(run.frame().primitives.size(), 1u);
  EXPECT_EQ(run.frame().primitives[0].request.id, rib::RequestId::Cone);
}

}  // namespace
}  // namespace ribfarm::state
