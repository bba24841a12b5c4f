#include "renderer/rib/RibLexer.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <vector>

#include "renderer/rib/NumberText.h"

namespace ribfarm::rib {
namespace {

enum CharClass : uint8_t { kOther, kSpace, kNewline, kDigit, kSign, kDot, kAlpha, kQuote, kHash, kOpen, kClose, kBinary };

constexpr std::array<uint8_t, 256> makeClasses() {
  std::array<uint8_t, 256> t{};
  for (int c = 0; c < 256; ++c) {
    uint8_t k = kOther;
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v' || c == 0) k = kSpace;
    else if (c == '\n') k = kNewline;
    else if (c >= '0' && c <= '9') k = kDigit;
    else if (c == '-' || c == '+') k = kSign;
    else if (c == '.') k = kDot;
    else if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_') k = kAlpha;
    else if (c == '"') k = kQuote;
    else if (c == '#') k = kHash;
    else if (c == '[') k = kOpen;
    else if (c == ']') k = kClose;
    else if (c >= 0x80) k = kBinary;
    t[c] = k;
  }
  return t;
}
constexpr auto kClass = makeClasses();

inline bool isNumberChar(unsigned char c) {
  uint8_t k = kClass[c];
  return k == kDigit || k == kSign || k == kDot || c == 'e' || c == 'E';
}
inline bool isIdentChar(unsigned char c) {
  uint8_t k = kClass[c];
  return k == kAlpha || k == kDigit;
}

bool fastNumber(const NumberText& n, float& out) { return fastFloat(n, out); }
bool fastNumber(const NumberText& n, int32_t& out) { return fastInt(n, out); }

struct NumberRunScan {
  size_t taken = 0;
  int64_t lines = 0;
};

// The loop of RibLexer::lexNumberRun, for one element type. It counts in locals, which the
// pushes cannot alias, so that they stay in registers.
template <class T>
const char* scanNumberRun(std::vector<T>& out, size_t room, const char* p, const char* end, bool atEof,
                          NumberRunScan& result) {
  size_t taken = 0;
  int64_t lines = 0;
  while (p < end && taken < room) {
    const uint8_t k = kClass[static_cast<unsigned char>(*p)];
    if (k == kSpace) {
      ++p;
      continue;
    }
    if (k == kNewline) {
      ++lines;
      ++p;
      continue;
    }
    if (k != kDigit && k != kSign && k != kDot) break;
    NumberText number;
    const char* q = scanNumberText(p, end, number);
    if (q == p || (q == end && !atEof) || (q < end && isNumberChar(static_cast<unsigned char>(*q)))) break;
    T value;
    if (!fastNumber(number, value)) break;
    out.push_back(value);
    ++taken;
    p = q;
  }
  result = {taken, lines};
  return p;
}

}  // namespace

void RibLexer::feed(const char* data, size_t size) {
  if (stopped_) return;
  if (pending_.empty()) {
    size_t used = lex(data, data + size, false);
    offset_ += int64_t(used);
    pending_.assign(data + used, size - used);
  } else {
    pending_.append(data, size);
    size_t used = lex(pending_.data(), pending_.data() + pending_.size(), false);
    offset_ += int64_t(used);
    pending_.erase(0, used);
  }
}

void RibLexer::finish() {
  if (!stopped_) {
    size_t used = lex(pending_.data(), pending_.data() + pending_.size(), true);
    offset_ += int64_t(used);
    pending_.clear();
  }
  if (!stopped_) binary_.finish();
}

void RibLexer::locate(SourceLocation& where) const {
  where.file = sourceName_;
  where.line = sawBinary_ ? 0 : line_;
  where.offset = offset_ + (tokenStart_ && bufBegin_ ? tokenStart_ - bufBegin_ : 0);
}

// An unfinished token at the end is left for the next call unless atEof.
size_t RibLexer::lex(const char* begin, const char* end, bool atEof) {
  bufBegin_ = begin;
  const char* p = begin;
  while (p < end && !stopped_) {
    tokenStart_ = p;
    const unsigned char c = static_cast<unsigned char>(*p);
    switch (kClass[c]) {
      case kSpace: ++p; break;
      case kNewline: ++line_; ++p; break;
      case kDigit:
      case kSign:
      case kDot: {
        const char* q = lexNumber(p, end, atEof);
        if (!q) return size_t(p - begin);
        p = q;
        break;
      }
      case kAlpha: {
        const char* q = p + 1;
        while (q < end && isIdentChar(static_cast<unsigned char>(*q))) ++q;
        if (q == end && !atEof) return size_t(p - begin);
        tokens_.identifier(std::string_view(p, size_t(q - p)));
        p = q;
        break;
      }
      case kQuote: {
        const char* q = lexString(p, end, atEof);
        if (!q) return size_t(p - begin);
        p = q;
        break;
      }
      case kHash: {
        const char* nl = static_cast<const char*>(std::memchr(p, '\n', size_t(end - p)));
        if (!nl && !atEof) return size_t(p - begin);
        const char* stop = nl ? nl : end;
        comment(std::string_view(p + 1, size_t(stop - p - 1)));
        p = stop;
        break;
      }
      case kOpen: tokens_.arrayBegin(); ++p; break;
      case kClose: tokens_.arrayEnd(); ++p; break;
      case kBinary: {
        sawBinary_ = true;
        const char* q = binary_.decode(p, end);
        if (binary_.lost()) stop();
        if (!q) {
          if (!atEof) return size_t(p - begin);
          tokens_.report(ErrorCode::Syntax, Severity::Error, "binary data cut off at end of stream");
          return size_t(end - begin);
        }
        p = q;
        break;
      }
      default: {
        tokens_.unreadable(ErrorCode::Syntax, "unexpected character '" + std::string(1, char(c)) + "'");
        ++p;
        break;
      }
    }
  }
  tokenStart_ = nullptr;
  return size_t(p - begin);
}

// A number, or a run of them inside a numeric array. Returns the byte after it, or nullptr
// when the buffer may end inside it.
const char* RibLexer::lexNumber(const char* p, const char* end, bool atEof) {
  const NumberRun run = tokens_.numberRun();
  if (run.floats || run.ints) {
    const char* q = lexNumberRun(run, p, end, atEof);
    if (q != p) return q;
  }
  NumberText number;
  const char* q = scanNumberText(p, end, number);
  // The token runs over every number character, well formed or not ("1-2" is one bad token).
  if (q == p) q = p + 1;
  while (q < end && isNumberChar(static_cast<unsigned char>(*q))) {
    number.simple = false;
    ++q;
  }
  if (q == end && !atEof) return nullptr;
  tokens_.numberText(std::string_view(p, size_t(q - p)), number);
  return q;
}

// Inside a numeric array: the bulk of a big RIB is runs of short numbers separated by blanks.
// Converts as many as the fast paths take, straight into the array; stops (leaving the token
// to the general path) at anything else: a bracket, a long or malformed number, the end of the
// buffer, or a limit that the general path then reports.
const char* RibLexer::lexNumberRun(const NumberRun& run, const char* p, const char* end, bool atEof) {
  const size_t room = std::min(run.elementRoom, run.byteRoom / 4);
  NumberRunScan scan;
  const char* q = run.floats ? scanNumberRun(*run.floats, room, p, end, atEof, scan)
                             : scanNumberRun(*run.ints, room, p, end, atEof, scan);
  line_ += scan.lines;
  if (scan.taken > 0) tokens_.numberRunDone(scan.taken, false);
  return q;
}

// A quoted ASCII string with C escapes. Returns the byte after the closing quote, or nullptr
// when the string is not complete yet.
const char* RibLexer::lexString(const char* p, const char* end, bool atEof) {
  const char* q = p + 1;
  // Fast path: no escapes, no newlines.
  while (q < end && *q != '"' && *q != '\\' && *q != '\n') ++q;
  if (q == end || *q != '"') return lexEscapedString(p, q, end, atEof);
  if (size_t(q - p - 1) > limits_.maxStringBytes) {
    tokens_.unreadable(ErrorCode::Limit, "string longer than the limit of " + std::to_string(limits_.maxStringBytes) + " bytes");
    return q + 1;
  }
  string(std::string_view(p + 1, size_t(q - p - 1)));
  return q + 1;
}

// The rest of a string from q, the first escape or newline in it.
const char* RibLexer::lexEscapedString(const char* p, const char* q, const char* end, bool atEof) {
  std::string s(p + 1, size_t(q - p - 1));
  int64_t lines = 0;
  while (q < end) {
    char ch = *q;
    if (ch == '"') {
      line_ += lines;
      string(s);
      return q + 1;
    }
    if (ch == '\n') ++lines;
    if (ch == '\\') {
      if (q + 1 >= end) break;
      char e = q[1];
      q += 2;
      switch (e) {
        case 'n': s += '\n'; break;
        case 't': s += '\t'; break;
        case 'r': s += '\r'; break;
        case 'b': s += '\b'; break;
        case 'f': s += '\f'; break;
        case '\n': ++lines; break;  // line continuation
        case '\r': if (q < end && *q == '\n') { ++q; ++lines; } break;
        default:
          if (e >= '0' && e <= '7') {
            int v = e - '0';
            for (int k = 0; k < 2 && q < end && *q >= '0' && *q <= '7'; ++k) v = v * 8 + (*q++ - '0');
            s += char(v);
          } else {
            s += e;  // \\, \", and unknown escapes stand for the character itself
          }
      }
    } else {
      s += ch;
      ++q;
    }
    if (s.size() > limits_.maxStringBytes) break;
  }
  if (s.size() > limits_.maxStringBytes) {
    tokens_.report(ErrorCode::Limit, Severity::Error, "string longer than the limit of " + std::to_string(limits_.maxStringBytes) + " bytes");
    stop();
    return end;
  }
  if (!atEof) return nullptr;
  line_ += lines;
  tokens_.unreadable(ErrorCode::Syntax, "unterminated string at end of stream");
  return end;
}

// Source markers move the position; other comments go to the sink.
void RibLexer::comment(std::string_view text) {
  bool structure = !text.empty() && text.front() == '#';
  if (structure) text.remove_prefix(1);
  if (structure)
    if (auto where = parseSourceMarker(text)) {
      // The newline that ends this comment makes the next line the marker's.
      if (!where->file.empty()) sourceName_ = std::move(where->file);
      line_ = where->line - 1;
      return;
    }
  tokens_.comment(text, structure);
}

void RibLexer::string(std::string_view text) {
  if (!binary_.defines(text)) tokens_.string(text);
}

}  // namespace ribfarm::rib
