// Calls that cannot be written are reported through the error handler with their RISpec code
// and severity, and leave the stream (and the process) intact.
#include <string>

#include "tests/ri/RiTestSupport.h"

namespace ribfarm::ri::test {
namespace {

using rib::RequestId;

class RiErrorTest : public RiTest {
 protected:
  static void expectOneError(RtInt code, const std::string& messagePart) {
    ASSERT_EQ(reportedErrors().size(), 1u);
    EXPECT_EQ(reportedErrors()[0].code, code);
    EXPECT_EQ(RiLastError, code);
    EXPECT_NE(reportedErrors()[0].message.find(messagePart), std::string::npos) << reportedErrors()[0].message;
    reportedErrors().clear();
  }
};

TEST_F(RiErrorTest, CallsBeforeRiBeginAreNotStarted) {
  RiSphere(1, -1, 1, 360, RI_NULL);
  expectOneError(RIE_NOTSTARTED, "RiSphere");
  EXPECT_EQ(reportedErrors().size(), 0u);
  RiWorldEnd();
  EXPECT_EQ(RiLastError, RIE_NOTSTARTED);
  EXPECT_EQ(RiLightSource(RI_POINTLIGHT, RI_NULL), nullptr);
  EXPECT_EQ(RiObjectBegin(), nullptr);
  EXPECT_EQ(RiDeclare("x", "float"), nullptr);
  RiEnd();
  RiArchiveRecord(RI_COMMENT, "nothing to write to");
  EXPECT_EQ(reportedErrors().size(), 6u);
  for (const auto& e : reportedErrors()) {
    EXPECT_EQ(e.code, RIE_NOTSTARTED);
    EXPECT_EQ(e.severity, RIE_ERROR);
  }
}

TEST_F(RiErrorTest, UnreachableCoordinatorIsNoFile) {
  RiBegin("ribfarm://127.0.0.1:1");  // nothing listens on port 1
  expectOneError(RIE_NOFILE, "\"ribfarm://127.0.0.1:1\": Connection refused");
  EXPECT_EQ(RiGetContext(), nullptr);
  RiWorldBegin();
  expectOneError(RIE_NOTSTARTED, "RiWorldBegin");
}

TEST_F(RiErrorTest, UnopenableFileIsNoFile) {
  RiBegin("/nonexistent-dir/out.rib");
  expectOneError(RIE_NOFILE, "/nonexistent-dir/out.rib");
  EXPECT_EQ(reportedErrors().size(), 0u);
  EXPECT_EQ(RiGetContext(), nullptr);
}

TEST_F(RiErrorTest, BadTokensAreSkippedAndTheRequestKept) {
  std::string path = outputPath(".rib");
  RiBegin(path.c_str());
  RtFloat value = 1, kd = 0.5f;
  RiSurface(RI_PLASTIC, "nosuchparameter", &value, RI_KD, &kd, RI_NULL);
  expectOneError(RIE_BADTOKEN, "undeclared parameter \"nosuchparameter\"");
  RiSurface(RI_MATTE, "uniform flot Ka", &value, RI_NULL);
  expectOneError(RIE_BADTOKEN, "malformed inline declaration");
  RiSurface(RI_MATTE, RI_KA, nullptr, RI_NULL);
  expectOneError(RIE_MISSINGDATA, "\"Ka\" has no value");
  RiEnd();
  ReadBack rb = readBack(path);
  EXPECT_TRUE(rb.diagnostics.empty());
  ASSERT_EQ(rb.requests.size(), 4u);
  ASSERT_EQ(rb.requests[1].params.size(), 1u);
  EXPECT_EQ(rb.requests[1].params[0].name, "Kd");
  EXPECT_TRUE(rb.requests[2].params.empty());
  EXPECT_TRUE(rb.requests[3].params.empty());
}

TEST_F(RiErrorTest, RefusedRequestsAreNotWritten) {
  std::string path = outputPath(".rib");
  RiBegin(path.c_str());
  RiAttributeEnd();
  expectOneError(RIE_NESTING, "no AttributeBegin block to end");
  RiWorldBegin();
  RiAttributeBegin();
  RiWorldEnd();
  expectOneError(RIE_NESTING, "the innermost open block is AttributeBegin");
  RiIlluminate(reinterpret_cast<RtLightHandle>(intptr_t(9)), RI_TRUE);
  expectOneError(RIE_BADHANDLE, "light handle");
  RiObjectInstance(nullptr);
  expectOneError(RIE_BADHANDLE, "object handle");
  RtFloat P[5 * 4 * 3] = {};
  RiPatchMesh(RI_BICUBIC, 5, RI_NONPERIODIC, 4, RI_NONPERIODIC, RI_P, P, RI_NULL);  // 5 does not fit step 3
  expectOneError(RIE_CONSISTENCY, "basis steps");
  RiPolygon(-1, RI_P, P, RI_NULL);
  expectOneError(RIE_RANGE, "negative vertex count");
  RiPixelFilter([](RtFloat, RtFloat, RtFloat, RtFloat) { return 1.f; }, 2, 2);
  expectOneError(RIE_INCAPABLE, "standard filter functions");
  EXPECT_EQ(RiDeclare("odd", "uniform sometype"), nullptr);
  expectOneError(RIE_SYNTAX, "malformed declaration");
  RiSurface(nullptr, RI_NULL);
  expectOneError(RIE_MISSINGDATA, "RiSurface");
  RiGeneralPolygon(2, nullptr, RI_NULL);
  expectOneError(RIE_MISSINGDATA, "NULL instead of an array");
  RiColorSamples(0, nullptr, nullptr);
  expectOneError(RIE_RANGE, "at least one color sample");
  RiArchiveRecord("diary", "text");
  expectOneError(RIE_BADTOKEN, "record type");
  RtString fmt = "jpeg";
  RiOption("rib", "format", &fmt, RI_NULL);
  expectOneError(RIE_BADTOKEN, "\"rib\" option");
  RiContext(reinterpret_cast<RtContextHandle>(intptr_t(1)));
  expectOneError(RIE_BADHANDLE, "not an open context");
  RtPoint pts[1] = {{0, 0, 0}};
  EXPECT_EQ(RiTransformPoints(RI_CAMERA, RI_WORLD, 1, pts), nullptr);
  ASSERT_EQ(reportedErrors().size(), 1u);
  EXPECT_EQ(reportedErrors()[0].severity, RIE_WARNING);
  expectOneError(RIE_INCAPABLE, "cannot transform");
  RiAttributeEnd();
  RiWorldEnd();
  RiWorldBegin();  // left open
  RiEnd();
  expectOneError(RIE_NESTING, "left open");

  ReadBack rb = readBack(path);
  EXPECT_TRUE(rb.diagnostics.empty());
  std::vector<RequestId> ids;
  for (const auto& r : rb.requests) ids.push_back(r.id);
  EXPECT_EQ(ids, (std::vector<RequestId>{RequestId::version, RequestId::WorldBegin, RequestId::AttributeBegin,
                                         RequestId::AttributeEnd, RequestId::WorldEnd, RequestId::WorldBegin}));
}

TEST_F(RiErrorTest, ErrorHandlerSemantics) {
  RiErrorHandler(RiErrorIgnore);
  RiSphere(1, -1, 1, 360, RI_NULL);
  EXPECT_EQ(RiLastError, RIE_NOTSTARTED);
  RiErrorHandler(nullptr);  // refused: the ignoring handler stays
  EXPECT_EQ(RiLastError, RIE_MISSINGDATA);
  testing::internal::CaptureStderr();
  RiErrorHandler(RiErrorPrint);
  RiCone(1, 1, 360, RI_NULL);
  std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_NE(printed.find("RIE_NOTSTARTED"), std::string::npos) << printed;
  EXPECT_NE(printed.find("RiCone"), std::string::npos) << printed;
  EXPECT_TRUE(reportedErrors().empty());
}

TEST_F(RiErrorTest, ErrorAbortExitsOnErrors) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        RiErrorHandler(RiErrorAbort);
        RiSphere(1, -1, 1, 360, RI_NULL);
      },
      testing::ExitedWithCode(1), "RIE_NOTSTARTED");
}

TEST_F(RiErrorTest, ErrorAbortOnlyPrintsWarnings) {
  RiErrorHandler(RiErrorAbort);
  testing::internal::CaptureStderr();
  RiErrorAbort(RIE_INCAPABLE, RIE_WARNING, "just a warning");
  EXPECT_NE(testing::internal::GetCapturedStderr().find("just a warning"), std::string::npos);
}

}  // namespace
}  // namespace ribfarm::ri::test
