#pragma once
// What the RIB lexer hands on: tokens, and the diagnostics that come from reading them. The
// request assembler is the one sink in the reader; the lexer's tests record them instead.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "renderer/rib/Diagnostics.h"
#include "renderer/rib/Request.h"

namespace ribfarm::rib {

struct NumberText;

// Where a run of numbers inside an open numeric array goes: straight into the array, the bulk
// of a big RIB skipping one call per number. No array (both null): the numbers come one by one.
struct NumberRun {
  FloatArray* floats = nullptr;
  IntArray* ints = nullptr;
  size_t elementRoom = 0;  // values the array limit still allows
  size_t byteRoom = 0;     // bytes the request limit still allows
  bool positional = false; // the array is a positional argument, not a parameter value
};

class TokenSink {
 public:
  virtual ~TokenSink() = default;

  virtual void identifier(std::string_view name) = 0;
  // An ASCII number: its text (for diagnostics, and for what scanNumberText leaves to
  // from_chars) and its scanned form.
  virtual void numberText(std::string_view text, const NumberText& number) = 0;
  // A binary integer, `width` bytes wide as it was encoded.
  virtual void integer(int64_t value, int width) = 0;
  virtual void real(double value) = 0;
  virtual void string(std::string_view text) = 0;
  // A binary float array: `count` big-endian IEEE floats, standing for a bracketed array.
  virtual void floatArray(const unsigned char* bigEndian, size_t count) = 0;
  virtual void arrayBegin() = 0;
  virtual void arrayEnd() = 0;
  // `structure`: a "##" comment (the text without either '#').
  virtual void comment(std::string_view text, bool structure) = 0;

  virtual NumberRun numberRun() = 0;
  // After filling a NumberRun: `taken` values went in. `overRequest`: the next value found no
  // room under the request limit, which is reported now.
  virtual void numberRunDone(size_t taken, bool overRequest) = 0;

  virtual void report(ErrorCode code, Severity severity, std::string message) = 0;
  // A token that could not be read: reported, and the request it belongs to is not emitted.
  virtual void unreadable(ErrorCode code, std::string message) = 0;
  // A request whose name could not be decoded: reported; the request before it ends and the
  // arguments after it are skipped.
  virtual void undecodableRequest(ErrorCode code, std::string message) = 0;
};

}  // namespace ribfarm::rib
