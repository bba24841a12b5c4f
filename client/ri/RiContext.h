#pragma once
// One context opened by RiBegin: its RIB output, its declarations, the blocks open, and the
// graphics state that decides how many values a parameter holds (Basis steps, ColorSamples).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/rib/Declaration.h"
#include "renderer/rib/PrimitiveCounts.h"
#include "renderer/rib/RibWriter.h"
#include "client/ri/RiOutput.h"
#include "client/ri/ri.h"

namespace ribfarm::ri {

struct OutputOptions {
  rib::RibEncoding encoding = rib::RibEncoding::Ascii;
  bool gzip = false;
};

class Context {
 public:
  // Opens the output (see RibOutput) and writes the RIB header. Throws RiError.
  Context(const std::string& name, OutputOptions options);

  // Checks the request against the open blocks (RIE_NESTING), takes the state it sets, and
  // writes it. Throws RiError and writes nothing when it is out of place.
  void write(const rib::Request& r);
  // A comment ("#text") or structure comment ("##text"), one per line of `text`.
  void comment(std::string_view text, bool structure);
  // Text put into the stream as it is, between requests.
  void verbatim(std::string_view text);
  // Ends the stream. Throws RiError (after closing) for blocks left open or a failed write.
  void end();

  rib::DeclarationTable& declarations() { return declarations_; }
  rib::BasisSteps basisSteps() const { return state_.basis; }
  int colorComponents() const { return state_.colorComponents; }

  // Handles are numbered from 1 in each context, as RIB writes them.
  int32_t newLight() { return ++lights_; }
  int32_t newObject() { return ++objects_; }
  // The number of a handle this context gave out; throws RIE_BADHANDLE for any other.
  int32_t light(RtLightHandle handle) const;
  int32_t object(RtObjectHandle handle) const;

 private:
  struct GraphicsState {
    rib::BasisSteps basis;  // an attribute
    int colorComponents = 3;  // an option
  };
  struct Block {
    rib::RequestId opener;
    GraphicsState saved;
  };
  void checkNesting(const rib::Request& r);
  void throwIfWriteFailed();

  std::unique_ptr<RibOutput> out_;
  rib::RibWriter writer_;
  rib::DeclarationTable declarations_;
  GraphicsState state_;
  std::vector<Block> blocks_;
  int32_t lights_ = 0;
  int32_t objects_ = 0;
  bool writeFailureReported_ = false;
};

// Handles are the numbers RIB uses, carried in the pointer.
inline RtPointer handleFromNumber(int32_t n) { return reinterpret_cast<RtPointer>(intptr_t(n)); }

}  // namespace ribfarm::ri
