#pragma once
// What the C API tests share: reading the written RIB back with ribfarm's reader, recording
// the errors the API reports, and a fixture that resets the process-wide API state.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "client/ri/ri.h"
#include "renderer/rib/RibReader.h"

namespace ribfarm::ri::test {

// Everything a RIB file delivers to a handler.
struct ReadBack : rib::RequestHandler {
  std::vector<rib::Request> requests;
  std::vector<std::pair<std::string, bool>> comments;  // text, structure
  std::vector<rib::Diagnostic> diagnostics;

  void request(const rib::Request& r) override { requests.push_back(r); }
  void comment(std::string_view text, bool structure, const rib::SourceLocation&) override {
    comments.emplace_back(std::string(text), structure);
  }
};

ReadBack readBack(const std::string& path);

struct ReportedError {
  RtInt code;
  RtInt severity;
  std::string message;
};

// The RtErrorHandler the tests install, and what it has received.
RtVoid recordError(RtInt code, RtInt severity, RtString message);
std::vector<ReportedError>& reportedErrors();

// Sets the encoding of the contexts opened afterwards through RiOption("rib", ...).
void selectOutput(RtString format, RtString compression);

class RiTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  // A file name of this test's own (tests run in parallel).
  std::string outputPath(const std::string& suffix) const;
};

// The values of parameter `name` of r; fails the test when r has no such parameter.
const rib::FloatArray& floatParam(const rib::Request& r, std::string_view name);

}  // namespace ribfarm::ri::test
