#pragma once
// Assembles tokens into requests: fits positional arguments to the request's signature
// (Requests.ri), types parameter values by their declarations, and emits each request to
// the handler once it is known to be complete. Errors drop the request they are in, and
// reading goes on at the next request.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "renderer/rib/Declaration.h"
#include "renderer/rib/Diagnostics.h"
#include "renderer/rib/ReaderLimits.h"
#include "renderer/rib/Request.h"
#include "renderer/rib/RequestHandler.h"
#include "renderer/rib/RibLexer.h"
#include "renderer/rib/Signature.h"
#include "renderer/rib/TokenSink.h"

namespace ribfarm::rib {

class RequestAssembler final : public TokenSink {
 public:
  // `position` names where each token and diagnostic is in the stream.
  RequestAssembler(RequestHandler& handler, const DiagnosticSink& sink, const ReaderLimits& limits,
                   DeclarationTable& declarations, const RibLexer& position)
      : handler_(handler), sink_(sink), limits_(limits), decls_(declarations), position_(position) {}

  // End of stream: completes the last request.
  void finish();
  size_t errorCount() const { return errors_; }

  void identifier(std::string_view name) override;
  void numberText(std::string_view text, const NumberText& number) override;
  void integer(int64_t value, int width) override;
  void real(double value) override;
  void string(std::string_view text) override;
  void floatArray(const unsigned char* bigEndian, size_t count) override;
  void arrayBegin() override;
  void arrayEnd() override;
  void comment(std::string_view text, bool structure) override;
  NumberRun numberRun() override;
  void numberRunDone(size_t taken, bool overRequest) override;
  void report(ErrorCode code, Severity severity, std::string message) override;
  void unreadable(ErrorCode code, std::string message) override;
  void undecodableRequest(ErrorCode code, std::string message) override;

 private:
  enum class Phase : uint8_t { Idle, Positional, ParamName, ParamValue, Skipping };
  enum class ArrayKind : uint8_t { None, Undecided, Floats, Ints, Strings };

  void beginRequest(RequestId id);
  void completeRequest();
  void checkArgumentCount();
  void checkFixedArrays();
  // Tracks block depth; true for a request inside blocks deeper than the limit.
  bool tooDeep();
  void dropRequest();
  void flushHeldComments();
  const Slot* currentSlot() const;
  void advanceSlot();
  bool formsAccept(SlotKind token) const;
  void acceptPositionalNumber(double value, bool isInteger, std::string_view text, int width);
  void appendLooseNumber(const Slot& slot, double value, bool isInteger, std::string_view text, int width);
  void appendString(std::string_view text);
  void setStringValue(std::string_view text);
  void acceptPositionalString(std::string_view text);
  void openArray(ArrayKind kind);
  void appendNumber(double value, bool isInteger, std::string_view text, int width);
  void closeArray();
  void unwrapScalar(const Slot& slot, Arg& a);
  void beginParameter(std::string_view token);
  void maybeCompleteFixed();
  bool countValue(size_t bytes);
  // Accounts for `elements` more array values; false (reported once) past a limit.
  bool makeRoom(size_t elements, size_t bytes);
  // A number given where an integer is needed; nullopt (reported) if fractional or too big.
  std::optional<int32_t> integerValue(double value, bool isInteger, std::string_view text);

  void error(ErrorCode code, std::string message);
  void warning(ErrorCode code, std::string message);

  RequestHandler& handler_;
  const DiagnosticSink& sink_;
  const ReaderLimits& limits_;
  DeclarationTable& decls_;
  const RibLexer& position_;
  size_t errors_ = 0;
  int64_t junkLine_ = 0;  // line of the last unknown request

  // the request being assembled
  Phase phase_ = Phase::Idle;
  Request cur_;
  const Signature* sig_ = nullptr;
  std::array<bool, 4> formAlive_{};
  size_t slot_ = 0;        // current positional slot
  size_t looseCount_ = 0;  // loose numbers given to an array slot so far
  bool looseOpen_ = false; // the current slot is an array being filled by loose numbers
  bool bad_ = false;       // an error was reported: do not emit this request
  int depth_ = 0;          // blocks open (FrameBegin, AttributeBegin, ...), ignored ones too
  size_t requestBytes_ = 0;
  std::vector<std::pair<std::string, bool>> heldComments_;
  SourceLocation heldCommentsWhere_;

  // the array being filled
  ArrayKind array_ = ArrayKind::None;
  bool arrayDiscard_ = false;
  size_t arrayCount_ = 0;
  FloatArray* floats_ = nullptr;
  IntArray* ints_ = nullptr;
  StringArray* strings_ = nullptr;
  Parameter* param_ = nullptr;  // the parameter whose value is being read
};

}  // namespace ribfarm::rib
