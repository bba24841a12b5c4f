#include "tests/ri/RiTestSupport.h"

#include <unistd.h>

namespace ribfarm::ri::test {

ReadBack readBack(const std::string& path) {
  ReadBack rb;
  rib::RibReader reader(rb, [&rb](const rib::Diagnostic& d) { rb.diagnostics.push_back(d); });
  reader.readFile(path);
  return rb;
}

std::vector<ReportedError>& reportedErrors() {
  static std::vector<ReportedError> errors;
  return errors;
}

RtVoid recordError(RtInt code, RtInt severity, RtString message) {
  reportedErrors().push_back({code, severity, message});
}

void selectOutput(RtString format, RtString compression) {
  RiOption("rib", "format", &format, "compression", &compression, RI_NULL);
}

void RiTest::SetUp() {
  reportedErrors().clear();
  RiErrorHandler(recordError);
  selectOutput("ascii", "none");
}

void RiTest::TearDown() {
  // Leave no context open for the next test.
  while (RiGetContext()) RiEnd();
}

std::string RiTest::outputPath(const std::string& suffix) const {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return ::testing::TempDir() + "ri_" + info->test_suite_name() + "_" + info->name() + "_" + std::to_string(getpid()) + suffix;
}

const rib::FloatArray& floatParam(const rib::Request& r, std::string_view name) {
  static const rib::FloatArray none;
  const rib::Parameter* p = r.param(name);
  EXPECT_TRUE(p && p->floats()) << r.name() << " has no float parameter " << name;
  return p && p->floats() ? *p->floats() : none;
}

}  // namespace ribfarm::ri::test
