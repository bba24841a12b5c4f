#include "renderer/rib/RequestAssembler.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "renderer/rib/ArgumentViews.h"
#include "renderer/rib/BigEndian.h"
#include "renderer/rib/NumberText.h"

namespace ribfarm::rib {
namespace {

std::string_view slotName(SlotKind k) {
  switch (k) {
    case SlotKind::Float: return "a float";
    case SlotKind::Int: return "an integer";
    case SlotKind::String: return "a string";
    case SlotKind::Handle: return "a light or object handle";
    case SlotKind::FloatArray: return "a float array";
    case SlotKind::IntArray: return "an integer array";
    case SlotKind::StringArray: return "a string array";
    case SlotKind::Basis: return "a basis name or matrix";
    case SlotKind::Params: return "a parameter name";
  }
  return "an argument";
}

// Which slots a token can fill directly. Arrays of one element also fill scalar slots.
bool acceptsNumber(SlotKind k) {
  return k == SlotKind::Float || k == SlotKind::Int || k == SlotKind::Handle || k == SlotKind::FloatArray ||
         k == SlotKind::IntArray || k == SlotKind::Basis;
}
bool acceptsString(SlotKind k) {
  return k == SlotKind::String || k == SlotKind::Handle || k == SlotKind::Basis || k == SlotKind::Params;
}
bool acceptsArray(SlotKind k) { return k != SlotKind::Params; }

// The token kinds formsAccept() is asked about.
constexpr SlotKind kNumberToken = SlotKind::Float;
constexpr SlotKind kStringToken = SlotKind::String;
constexpr SlotKind kArrayToken = SlotKind::FloatArray;

}  // namespace

void RequestAssembler::report(ErrorCode code, Severity severity, std::string message) {
  Diagnostic d;
  d.code = code;
  d.severity = severity;
  position_.locate(d.where);
  if (phase_ != Phase::Idle && phase_ != Phase::Skipping) {
    d.request = std::string(cur_.name());
    if (!position_.sawBinary()) d.where.line = cur_.where.line;
  }
  d.message = std::move(message);
  if (severity >= Severity::Error) ++errors_;
  if (sink_) sink_(d);
}

void RequestAssembler::error(ErrorCode code, std::string message) {
  report(code, Severity::Error, std::move(message));
  bad_ = true;
}

void RequestAssembler::warning(ErrorCode code, std::string message) { report(code, Severity::Warning, std::move(message)); }

void RequestAssembler::unreadable(ErrorCode code, std::string message) {
  report(code, Severity::Error, std::move(message));
  if (phase_ != Phase::Idle) bad_ = true;
}

void RequestAssembler::undecodableRequest(ErrorCode code, std::string message) {
  report(code, Severity::Error, std::move(message));
  if (phase_ != Phase::Idle) completeRequest();
  phase_ = Phase::Skipping;
}

void RequestAssembler::finish() {
  if (array_ != ArrayKind::None) {
    error(ErrorCode::Syntax, "unterminated array at end of stream (missing ']')");
    closeArray();
  }
  if (phase_ != Phase::Idle) completeRequest();
}

// ---------------------------------------------------------------------------------------------
// tokens

void RequestAssembler::comment(std::string_view text, bool structure) {
  if (phase_ == Phase::Idle || phase_ == Phase::Skipping) {
    SourceLocation where;
    position_.locate(where);
    handler_.comment(text, structure, where);
  } else {
    // Inside a request (between parameters): deliver after the request, keeping order.
    if (heldComments_.empty()) position_.locate(heldCommentsWhere_);
    heldComments_.emplace_back(std::string(text), structure);
  }
}

NumberRun RequestAssembler::numberRun() {
  NumberRun run;
  if (arrayDiscard_) return run;
  if (array_ == ArrayKind::Floats) run.floats = floats_;
  else if (array_ == ArrayKind::Ints) run.ints = ints_;
  else return run;
  run.elementRoom = limits_.maxArrayElements - std::min(arrayCount_, limits_.maxArrayElements);
  run.byteRoom = limits_.maxRequestBytes - std::min(requestBytes_, limits_.maxRequestBytes);
  run.positional = param_ == nullptr;
  return run;
}

void RequestAssembler::numberRunDone(size_t taken, bool overRequest) {
  arrayCount_ += taken;
  requestBytes_ += sizeof(int32_t) * taken;
  if (overRequest) countValue(sizeof(int32_t));
}
void RequestAssembler::identifier(std::string_view name) {
  if (array_ != ArrayKind::None) {
    error(ErrorCode::Syntax, "unterminated array (missing ']' before " + std::string(name) + ")");
    closeArray();
    if (phase_ == Phase::ParamValue) phase_ = Phase::ParamName;
  }
  // One error per line of junk ("set -x"): later words on it are taken as its arguments.
  bool junkContinues = phase_ == Phase::Skipping && junkLine_ == position_.line();
  if (phase_ != Phase::Idle) completeRequest();
  auto id = findRequest(name);
  if (!id) {
    phase_ = Phase::Skipping;
    if (junkContinues) return;
    junkLine_ = position_.line();
    report(ErrorCode::BadToken, Severity::Error, "unknown request '" + std::string(name) + "'");
    return;
  }
  beginRequest(*id);
}

void RequestAssembler::beginRequest(RequestId id) {
  cur_.id = id;
  cur_.args.clear();
  cur_.params.clear();
  position_.locate(cur_.where);
  sig_ = &signatureOf(id);
  for (size_t f = 0; f < formAlive_.size(); ++f) formAlive_[f] = f < sig_->forms.size();
  slot_ = 0;
  looseCount_ = 0;
  looseOpen_ = false;
  bad_ = false;
  requestBytes_ = 0;
  param_ = nullptr;
  phase_ = Phase::Positional;
  if (sig_->forms[0].slots.empty() && sig_->forms.size() == 1) completeRequest();
  else if (sig_->forms[0].slots.size() == 1 && sig_->forms[0].slots[0].kind == SlotKind::Params)
    phase_ = Phase::ParamName;
}

const Slot* RequestAssembler::currentSlot() const {
  for (size_t f = 0; f < sig_->forms.size(); ++f) {
    if (!formAlive_[f]) continue;
    const auto& slots = sig_->forms[f].slots;
    if (slot_ < slots.size()) return &slots[slot_];
  }
  return nullptr;
}

// Keeps alive only the forms whose current slot takes this kind of token; false if none does.
bool RequestAssembler::formsAccept(SlotKind token) const {
  for (size_t f = 0; f < sig_->forms.size(); ++f) {
    if (!formAlive_[f]) continue;
    const auto& slots = sig_->forms[f].slots;
    if (slot_ >= slots.size()) continue;
    SlotKind k = slots[slot_].kind;
    if ((token == kNumberToken && acceptsNumber(k)) || (token == kStringToken && acceptsString(k)) ||
        (token == kArrayToken && acceptsArray(k)))
      return true;
  }
  return false;
}

void RequestAssembler::advanceSlot() {
  ++slot_;
  looseCount_ = 0;
  looseOpen_ = false;
  // Forms that have run out of slots, while another still has some, are not the one given.
  for (size_t f = 0; f < sig_->forms.size(); ++f)
    if (formAlive_[f] && sig_->forms[f].slots.size() < slot_) formAlive_[f] = false;
}

bool RequestAssembler::makeRoom(size_t elements, size_t bytes) {
  if (arrayDiscard_) return false;
  if (arrayCount_ + elements > limits_.maxArrayElements) {
    error(ErrorCode::Limit, "array longer than the limit of " + std::to_string(limits_.maxArrayElements) + " elements");
    arrayDiscard_ = true;
    return false;
  }
  if (!countValue(bytes)) return false;
  arrayCount_ += elements;
  return true;
}

std::optional<int32_t> RequestAssembler::integerValue(double value, bool isInteger, std::string_view text) {
  auto shown = [&] { return text.empty() ? std::to_string(value) : std::string(text); };
  if (!isInteger && value != std::floor(value)) {
    error(ErrorCode::Syntax, "expected an integer, got " + shown());
    return std::nullopt;
  }
  if (value < double(std::numeric_limits<int32_t>::min()) || value > double(std::numeric_limits<int32_t>::max())) {
    error(ErrorCode::Range, "integer " + shown() + " out of range");
    return std::nullopt;
  }
  return int32_t(value);
}

bool RequestAssembler::countValue(size_t bytes) {
  requestBytes_ += bytes;
  if (requestBytes_ > limits_.maxRequestBytes) {
    if (!arrayDiscard_) error(ErrorCode::Limit, "request larger than the limit of " + std::to_string(limits_.maxRequestBytes) + " bytes");
    arrayDiscard_ = true;
    return false;
  }
  return true;
}

void RequestAssembler::maybeCompleteFixed() {
  if (phase_ == Phase::Positional && sig_->fixedArity && array_ == ArrayKind::None &&
      slot_ >= sig_->forms[0].slots.size())
    completeRequest();
}

void RequestAssembler::numberText(std::string_view text, const NumberText& number) {
  if (phase_ == Phase::Skipping) return;
  // The hot paths: big float and integer arrays of short numbers.
  if (!arrayDiscard_ && (array_ == ArrayKind::Floats || array_ == ArrayKind::Ints)) {
    bool fits = false;
    float f = 0;
    int32_t i = 0;
    if (array_ == ArrayKind::Floats) {
      fits = fastFloat(number, f);
      if (!fits) {
        const char* first = text.data() + (text.front() == '+' ? 1 : 0);
        auto [ptr, ec] = std::from_chars(first, text.data() + text.size(), f);
        fits = ec == std::errc() && ptr == text.data() + text.size();
      }
    } else {
      fits = fastInt(number, i);
    }
    if (fits) {
      if (makeRoom(1, 4)) {
        if (array_ == ArrayKind::Floats) floats_->push_back(f);
        else ints_->push_back(i);
      }
      return;
    }
  }
  // Integer text ("12", "-3") parses exactly; anything else goes through from_chars.
  bool isInteger = true;
  for (char ch : text)
    if (ch == '.' || ch == 'e' || ch == 'E') { isInteger = false; break; }
  double v = 0;
  const char* first = text.data() + (text.front() == '+' ? 1 : 0);
  auto [ptr, ec] = std::from_chars(first, text.data() + text.size(), v);
  if (ptr != text.data() + text.size() || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
    if (phase_ == Phase::Idle || phase_ == Phase::Skipping) {
      report(ErrorCode::Syntax, Severity::Error, "malformed number '" + std::string(text) + "'");
      return;
    }
    error(ErrorCode::Syntax, "malformed number '" + std::string(text) + "'");
    return;
  }
  if (ec == std::errc::result_out_of_range) {
    // from_chars leaves v alone here; strtod gives the signed infinity or the underflowed zero.
    v = std::strtod(std::string(text).c_str(), nullptr);
  }
  if (array_ != ArrayKind::None) appendNumber(v, isInteger, text, 0);
  else acceptPositionalNumber(v, isInteger, text, 0);
}

void RequestAssembler::integer(int64_t value, int width) {
  if (array_ != ArrayKind::None) appendNumber(double(value), true, {}, width);
  else acceptPositionalNumber(double(value), true, {}, width);
}

void RequestAssembler::real(double value) {
  if (array_ != ArrayKind::None) appendNumber(value, false, {}, 0);
  else acceptPositionalNumber(value, false, {}, 0);
}

void RequestAssembler::string(std::string_view text) {
  if (array_ != ArrayKind::None) {
    appendString(text);
    return;
  }
  switch (phase_) {
    case Phase::Idle:
      report(ErrorCode::Syntax, Severity::Error, "string \"" + std::string(text) + "\" outside a request");
      return;
    case Phase::Skipping: return;
    case Phase::ParamName: beginParameter(text); return;
    case Phase::ParamValue:
      if (param_) setStringValue(text);
      phase_ = Phase::ParamName;
      return;
    case Phase::Positional: break;
  }
  acceptPositionalString(text);
}

void RequestAssembler::appendString(std::string_view text) {
  if (array_ == ArrayKind::Undecided) {
    array_ = ArrayKind::Strings;
    if (param_) strings_ = &param_->value.emplace<StringArray>();
    else strings_ = &std::get<StringArray>(cur_.args.back() = StringArray{});
  }
  if (array_ != ArrayKind::Strings) {
    if (!arrayDiscard_) error(ErrorCode::Syntax, "string \"" + std::string(text) + "\" in a numeric array");
    arrayDiscard_ = true;
    return;
  }
  if (makeRoom(1, text.size() + sizeof(std::string))) strings_->emplace_back(text);
}

// An unbracketed string value ("name" "a"): a one-element array.
void RequestAssembler::setStringValue(std::string_view text) {
  if (param_->declared && param_->decl.storage() != Storage::Strings) {
    error(ErrorCode::Syntax, "parameter \"" + param_->token + "\" takes " + std::string(valueTypeName(param_->decl.type)) + " values, not a string");
    return;
  }
  param_->value.emplace<StringArray>().emplace_back(text);
  countValue(text.size());
}

void RequestAssembler::acceptPositionalString(std::string_view text) {
  if (looseOpen_) advanceSlot();
  if (!formsAccept(kStringToken)) {
    const Slot* s = currentSlot();
    error(ErrorCode::Syntax, s ? "expected " + std::string(slotName(s->kind)) + ", got string \"" + std::string(text) + "\""
                               : "too many arguments (string \"" + std::string(text) + "\")");
    phase_ = Phase::Skipping;  // nothing after this can be placed reliably
    return;
  }
  // A positional string slot takes the string; otherwise it starts the parameter list.
  bool positional = false;
  for (size_t f = 0; f < sig_->forms.size(); ++f) {
    if (formAlive_[f] && slot_ >= sig_->forms[f].slots.size()) formAlive_[f] = false;  // already complete
    if (!formAlive_[f]) continue;
    SlotKind k = sig_->forms[f].slots[slot_].kind;
    if (k != SlotKind::Params && acceptsString(k)) positional = true;
  }
  for (size_t f = 0; f < sig_->forms.size(); ++f) {
    if (!formAlive_[f]) continue;
    SlotKind k = sig_->forms[f].slots[slot_].kind;
    if (positional ? (k == SlotKind::Params || !acceptsString(k)) : k != SlotKind::Params) formAlive_[f] = false;
  }
  if (!positional) {
    phase_ = Phase::ParamName;
    beginParameter(text);
    return;
  }
  cur_.args.emplace_back(std::string(text));
  advanceSlot();
  maybeCompleteFixed();
}

void RequestAssembler::acceptPositionalNumber(double value, bool isInteger, std::string_view text, int width) {
  switch (phase_) {
    case Phase::Idle:
      report(ErrorCode::Syntax, Severity::Error, "number outside a request");
      return;
    case Phase::Skipping: return;
    case Phase::ParamName:
      error(ErrorCode::Syntax, "expected a parameter name, got a number");
      phase_ = Phase::Skipping;
      return;
    case Phase::ParamValue: {
      // An unbracketed scalar value ("Ka" 0): a one-element array.
      if (param_) {
        openArray(ArrayKind::Undecided);
        appendNumber(value, isInteger, text, width);
        closeArray();
      }
      phase_ = Phase::ParamName;
      return;
    }
    case Phase::Positional: break;
  }
  const Slot* s = currentSlot();
  if (s && looseOpen_ && !(s->kind == SlotKind::FloatArray || s->kind == SlotKind::IntArray || s->kind == SlotKind::Basis)) looseOpen_ = false;
  if (!looseOpen_ && !formsAccept(kNumberToken)) {
    error(ErrorCode::Syntax, s ? "expected " + std::string(slotName(s->kind)) + ", got a number" : "too many arguments");
    phase_ = Phase::Skipping;
    return;
  }
  s = currentSlot();
  for (size_t f = 0; f < sig_->forms.size(); ++f)
    if (formAlive_[f] && (slot_ >= sig_->forms[f].slots.size() || !acceptsNumber(sig_->forms[f].slots[slot_].kind)))
      formAlive_[f] = false;
  switch (s->kind) {
    case SlotKind::Float:
      cur_.args.emplace_back(float(value));
      advanceSlot();
      break;
    case SlotKind::Int:
    case SlotKind::Handle:
      cur_.args.emplace_back(integerValue(value, isInteger, text).value_or(0));
      advanceSlot();
      break;
    case SlotKind::FloatArray:
    case SlotKind::Basis:
    case SlotKind::IntArray: appendLooseNumber(*s, value, isInteger, text, width); break;
    default: break;
  }
  maybeCompleteFixed();
}

// Loose numbers fill an array slot ("Color 1 0 0", "ConcatTransform 1 0 0 0 ...").
void RequestAssembler::appendLooseNumber(const Slot& slot, double value, bool isInteger, std::string_view text, int width) {
  if (!looseOpen_) {
    if (slot.kind == SlotKind::IntArray) cur_.args.emplace_back(IntArray{});
    else cur_.args.emplace_back(FloatArray{});
    looseOpen_ = true;
    looseCount_ = 0;
  }
  ArrayKind saved = array_;
  array_ = slot.kind == SlotKind::IntArray ? ArrayKind::Ints : ArrayKind::Floats;
  floats_ = std::get_if<FloatArray>(&cur_.args.back());
  ints_ = std::get_if<IntArray>(&cur_.args.back());
  arrayCount_ = looseCount_;
  appendNumber(value, isInteger, text, width);
  array_ = saved;
  ++looseCount_;
  int fixed = slot.kind == SlotKind::Basis ? 16 : slot.fixedCount;
  if (fixed > 0 && looseCount_ == size_t(fixed)) advanceSlot();
}

void RequestAssembler::floatArray(const unsigned char* bigEndian, size_t count) {
  // A float array stands for a whole bracketed array.
  bool alone = array_ == ArrayKind::None;
  if (alone) {
    if (phase_ == Phase::Idle || phase_ == Phase::Skipping) {
      if (phase_ == Phase::Idle) report(ErrorCode::Syntax, Severity::Error, "array outside a request");
      return;
    }
    arrayBegin();
    if (array_ == ArrayKind::None) return;  // refused
  }
  if (array_ == ArrayKind::Undecided) {
    array_ = ArrayKind::Floats;
    if (param_) floats_ = &param_->value.emplace<FloatArray>();
    else floats_ = &std::get<FloatArray>(cur_.args.back() = FloatArray{});
  }
  if (array_ == ArrayKind::Floats) {
    if (makeRoom(count, count * sizeof(float))) {
      size_t at = floats_->size();
      floats_->resize(at + count);
      float* out = floats_->data() + at;
      for (size_t k = 0; k < count; ++k) {
        uint32_t u;
        std::memcpy(&u, bigEndian + 4 * k, 4);
        if constexpr (std::endian::native == std::endian::little) u = __builtin_bswap32(u);
        out[k] = std::bit_cast<float>(u);
      }
    }
  } else {
    for (size_t k = 0; k < count; ++k) appendNumber(double(floatFromBigEndian(bigEndian + 4 * k)), false, {}, 0);
  }
  if (alone) arrayEnd();
}

void RequestAssembler::arrayBegin() {
  if (array_ != ArrayKind::None) {
    error(ErrorCode::Syntax, "nested '[' inside an array");
    return;
  }
  switch (phase_) {
    case Phase::Idle: report(ErrorCode::Syntax, Severity::Error, "array outside a request"); return;
    case Phase::Skipping: return;
    case Phase::ParamName:
      error(ErrorCode::Syntax, "array without a parameter name");
      phase_ = Phase::Skipping;
      return;
    case Phase::ParamValue:
      if (!param_) {
        phase_ = Phase::Skipping;
        return;
      }
      openArray(ArrayKind::Undecided);
      return;
    case Phase::Positional: break;
  }
  if (looseOpen_) advanceSlot();
  if (!formsAccept(kArrayToken)) {
    const Slot* s = currentSlot();
    error(ErrorCode::Syntax, s ? "expected " + std::string(slotName(s->kind)) + ", got an array" : "too many arguments (an array)");
    phase_ = Phase::Skipping;
    return;
  }
  for (size_t f = 0; f < sig_->forms.size(); ++f)
    if (formAlive_[f] && (slot_ >= sig_->forms[f].slots.size() || !acceptsArray(sig_->forms[f].slots[slot_].kind)))
      formAlive_[f] = false;
  switch (currentSlot()->kind) {
    case SlotKind::Float:
    case SlotKind::FloatArray:
    case SlotKind::Basis: cur_.args.emplace_back(FloatArray{}); openArray(ArrayKind::Floats); break;
    case SlotKind::Int:
    case SlotKind::IntArray: cur_.args.emplace_back(IntArray{}); openArray(ArrayKind::Ints); break;
    case SlotKind::String:
    case SlotKind::StringArray: cur_.args.emplace_back(StringArray{}); openArray(ArrayKind::Strings); break;
    case SlotKind::Handle: cur_.args.emplace_back(IntArray{}); openArray(ArrayKind::Undecided); break;
    case SlotKind::Params: break;
  }
}

void RequestAssembler::openArray(ArrayKind kind) {
  array_ = kind;
  arrayDiscard_ = false;
  arrayCount_ = 0;
  floats_ = nullptr;
  ints_ = nullptr;
  strings_ = nullptr;
  if (phase_ == Phase::ParamValue || phase_ == Phase::ParamName) {
    if (param_->declared) {
      switch (param_->decl.storage()) {
        case Storage::Floats: array_ = ArrayKind::Floats; floats_ = &param_->value.emplace<FloatArray>(); break;
        case Storage::Ints: array_ = ArrayKind::Ints; ints_ = &param_->value.emplace<IntArray>(); break;
        case Storage::Strings: array_ = ArrayKind::Strings; strings_ = &param_->value.emplace<StringArray>(); break;
      }
    }
    return;
  }
  Arg& a = cur_.args.back();
  floats_ = std::get_if<FloatArray>(&a);
  ints_ = std::get_if<IntArray>(&a);
  strings_ = std::get_if<StringArray>(&a);
}

void RequestAssembler::appendNumber(double value, bool isInteger, std::string_view text, int width) {
  if (array_ == ArrayKind::Undecided) {
    // Undeclared parameter or handle array: numbers are taken as floats (handles as ints).
    if (param_) {
      array_ = ArrayKind::Floats;
      floats_ = &param_->value.emplace<FloatArray>();
    } else {
      array_ = ArrayKind::Ints;
      ints_ = &std::get<IntArray>(cur_.args.back());
    }
  }
  if (arrayDiscard_) return;
  switch (array_) {
    case ArrayKind::Floats:
      if (makeRoom(1, sizeof(float))) floats_->push_back(float(value));
      return;
    case ArrayKind::Ints: {
      // Binary writers differ on signedness: some write 200 as the one byte 0310. Counts and
      // indices cannot be negative, so in a positional integer array a 1- or 2-byte value with
      // its high bit set is read as unsigned (RibWriter writes negatives there in 4 bytes).
      if (width > 0 && width <= 2 && value < 0 && !param_) value += double(uint64_t(1) << (8 * width));
      auto v = integerValue(value, isInteger, text);
      if (!v) arrayDiscard_ = true;
      else if (makeRoom(1, sizeof(int32_t))) ints_->push_back(*v);
      return;
    }
    case ArrayKind::Strings:
      error(ErrorCode::Syntax, "number in a string array");
      arrayDiscard_ = true;
      return;
    default: return;
  }
}

void RequestAssembler::arrayEnd() {
  if (array_ == ArrayKind::None) {
    if (phase_ == Phase::Skipping) return;
    if (phase_ == Phase::Idle) report(ErrorCode::Syntax, Severity::Error, "']' without '['");
    else error(ErrorCode::Syntax, "']' without '['");
    return;
  }
  closeArray();
  if (phase_ == Phase::ParamValue) {
    phase_ = Phase::ParamName;
    return;
  }
  if (phase_ != Phase::Positional) return;
  unwrapScalar(*currentSlot(), cur_.args.back());
  advanceSlot();
  maybeCompleteFixed();
}

// Scalar slots given as one-element arrays become scalars.
void RequestAssembler::unwrapScalar(const Slot& slot, Arg& a) {
  auto expectOne = [&](size_t n) {
    if (n != 1) error(ErrorCode::Syntax, "expected " + std::string(slotName(slot.kind)) + ", got an array of " + std::to_string(n));
    return n == 1;
  };
  switch (slot.kind) {
    case SlotKind::Float: {
      auto& v = std::get<FloatArray>(a);
      float x = expectOne(v.size()) ? v[0] : 0.f;
      a = x;
      break;
    }
    case SlotKind::Int: {
      auto& v = std::get<IntArray>(a);
      int32_t x = expectOne(v.size()) ? v[0] : 0;
      a = x;
      break;
    }
    case SlotKind::String: {
      auto& v = std::get<StringArray>(a);
      std::string x = expectOne(v.size()) ? v[0] : std::string();
      a = std::move(x);
      break;
    }
    case SlotKind::Handle:
      if (auto* v = std::get_if<IntArray>(&a)) {
        int32_t x = expectOne(v->size()) ? (*v)[0] : 0;
        a = x;
      } else if (auto* sv = std::get_if<StringArray>(&a)) {
        std::string x = expectOne(sv->size()) ? (*sv)[0] : std::string();
        a = std::move(x);
      } else if (auto* fv = std::get_if<FloatArray>(&a)) {
        // A float array (binary RIB, or "[1.5]"): a handle only when it is one whole number, as
        // a loose number must be.
        int32_t x = expectOne(fv->size()) ? integerValue((*fv)[0], false, {}).value_or(0) : 0;
        a = x;
      }
      break;
    default: break;
  }
}

void RequestAssembler::closeArray() {
  array_ = ArrayKind::None;
  arrayDiscard_ = false;
  floats_ = nullptr;
  ints_ = nullptr;
  strings_ = nullptr;
}

void RequestAssembler::beginParameter(std::string_view token) {
  Parameter& p = cur_.params.emplace_back();
  p.token = std::string(token);
  if (auto parsed = decls_.resolve(token)) {
    p.name = std::string(parsed->name);
    p.decl = parsed->decl;
  } else {
    bool looksInline = token.find_first_of(" \t") != std::string_view::npos;
    p.name = p.token;
    p.declared = false;
    report(ErrorCode::BadToken, Severity::Warning,
           looksInline ? "malformed inline declaration \"" + p.token + "\"" : "undeclared parameter \"" + p.token + "\"");
  }
  param_ = &p;
  phase_ = Phase::ParamValue;
}

void RequestAssembler::dropRequest() {
  phase_ = Phase::Idle;
  param_ = nullptr;
  flushHeldComments();
}

void RequestAssembler::flushHeldComments() {
  if (heldComments_.empty()) return;
  auto comments = std::move(heldComments_);
  heldComments_.clear();
  for (const auto& [text, structure] : comments) handler_.comment(text, structure, heldCommentsWhere_);
}

void RequestAssembler::completeRequest() {
  if (phase_ == Phase::Skipping) {
    dropRequest();
    return;
  }
  if (phase_ == Phase::ParamValue) error(ErrorCode::Syntax, "parameter \"" + (param_ ? param_->token : std::string()) + "\" has no value");
  if (!bad_ && phase_ == Phase::Positional) checkArgumentCount();
  if (!bad_) checkFixedArrays();
  if (!bad_ && cur_.id == RequestId::Declare) {
    const auto declare = cur_.arg<DeclareArgs>();
    if (!decls_.declare(declare.name(), declare.declaration()))
      error(ErrorCode::Syntax, "malformed declaration \"" + declare.declaration() + "\" for \"" + declare.name() + "\"");
  }
  const bool deep = tooDeep();
  phase_ = Phase::Idle;
  param_ = nullptr;
  if (!bad_ && !deep) handler_.request(cur_);
  flushHeldComments();
}

// Some form must be complete.
void RequestAssembler::checkArgumentCount() {
  size_t filled = slot_ + (looseOpen_ ? 1 : 0);
  for (size_t f = 0; f < sig_->forms.size(); ++f)
    if (formAlive_[f] && filled == sig_->forms[f].positionalCount()) return;
  error(ErrorCode::Syntax, "expected " + std::to_string(sig_->forms[0].positionalCount()) + " arguments, got " + std::to_string(filled));
}

// Fixed-size arrays: exactly n elements; a basis is a name or 16 floats.
void RequestAssembler::checkFixedArrays() {
  const SignatureForm* form = nullptr;
  for (size_t f = 0; f < sig_->forms.size(); ++f)
    if (formAlive_[f] && sig_->forms[f].positionalCount() == cur_.args.size()) { form = &sig_->forms[f]; break; }
  if (!form) return;
  for (size_t k = 0; k < cur_.args.size() && !bad_; ++k) {
    const Slot& s = form->slots[k];
    const auto* v = std::get_if<FloatArray>(&cur_.args[k]);
    if (!v) continue;
    if (s.kind == SlotKind::FloatArray && s.fixedCount > 0 && v->size() != size_t(s.fixedCount))
      error(ErrorCode::Syntax, "argument " + std::to_string(k + 1) + " needs " + std::to_string(s.fixedCount) + " numbers, got " + std::to_string(v->size()));
    if (s.kind == SlotKind::Basis && v->size() != 16)
      error(ErrorCode::Syntax, "a basis matrix needs 16 numbers, got " + std::to_string(v->size()));
  }
}

bool RequestAssembler::tooDeep() {
  // Blocks past the limit are left out whole, their ends too, with one error where they
  // begin: each frame repeats the blocks open around it, so depth multiplies its cost.
  if (opensBlock(cur_.id) && ++depth_ > limits_.maxBlockDepth) {
    if (depth_ == limits_.maxBlockDepth + 1)
      error(ErrorCode::Limit, "blocks nested deeper than the limit of " + std::to_string(limits_.maxBlockDepth) +
                                  "; this one and what it holds are ignored");
    return true;
  }
  if (closesBlock(cur_.id) && depth_ > 0) return depth_-- > limits_.maxBlockDepth;
  return depth_ > limits_.maxBlockDepth;
}

}  // namespace ribfarm::rib
