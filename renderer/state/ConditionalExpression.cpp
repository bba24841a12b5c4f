#include "renderer/state/ConditionalExpression.h"

#include <regex.h>

#include <cctype>
#include <charconv>

namespace ribfarm::state {
namespace {

struct SyntaxError {
  std::string message;
};

std::optional<double> asNumber(const ExpressionValue& v) {
  if (const double* d = std::get_if<double>(&v)) return *d;
  const std::string& s = std::get<std::string>(v);
  double d = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), d);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return d;
}

std::string asText(const ExpressionValue& v) {
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  double d = std::get<double>(v);
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, end);
}

bool truthy(const ExpressionValue& v) {
  if (const double* d = std::get_if<double>(&v)) return *d != 0;
  return !std::get<std::string>(v).empty();
}

ExpressionValue boolean(bool b) { return b ? 1.0 : 0.0; }

// Recursive descent over the text; each level is one precedence level.
class Parser {
 public:
  Parser(std::string_view text, const VariableLookup& lookup) : text_(text), lookup_(lookup) {}

  ExpressionValue parseAll() {
    ExpressionValue v = parseOr();
    skipSpace();
    if (pos_ < text_.size()) fail("unexpected '" + std::string(text_.substr(pos_, 1)) + "'");
    return v;
  }

 private:
  [[noreturn]] void fail(std::string message) { throw SyntaxError{std::move(message)}; }

  void skipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }

  bool accept(std::string_view op) {
    skipSpace();
    if (text_.substr(pos_, op.size()) != op) return false;
    pos_ += op.size();
    return true;
  }

  ExpressionValue parseOr() {
    ExpressionValue v = parseAnd();
    while (accept("||")) {
      ExpressionValue rhs = parseAnd();  // both sides parsed, so errors on the right are found
      v = boolean(truthy(v) || truthy(rhs));
    }
    return v;
  }

  ExpressionValue parseAnd() {
    ExpressionValue v = parseNot();
    while (accept("&&")) {
      ExpressionValue rhs = parseNot();
      v = boolean(truthy(v) && truthy(rhs));
    }
    return v;
  }

  ExpressionValue parseNot() {
    skipSpace();
    if (text_.substr(pos_, 2) != "!=" && accept("!")) return boolean(!truthy(parseNot()));
    return parseComparison();
  }

  ExpressionValue parseComparison() {
    ExpressionValue lhs = parsePrimary();
    static constexpr std::string_view kOps[] = {"==", "!=", "<=", ">=", "=~", "<", ">"};
    for (std::string_view op : kOps) {
      if (!accept(op)) continue;
      ExpressionValue rhs = parsePrimary();
      if (op == "=~") return boolean(matches(asText(lhs), asText(rhs)));
      int order = compare(lhs, rhs);
      if (op == "==") return boolean(order == 0);
      if (op == "!=") return boolean(order != 0);
      if (op == "<") return boolean(order < 0);
      if (op == "<=") return boolean(order <= 0);
      if (op == ">") return boolean(order > 0);
      return boolean(order >= 0);
    }
    return lhs;
  }

  static int compare(const ExpressionValue& a, const ExpressionValue& b) {
    auto na = asNumber(a), nb = asNumber(b);
    bool numeric = na && nb && (std::holds_alternative<double>(a) || std::holds_alternative<double>(b));
    if (numeric) return *na < *nb ? -1 : (*na > *nb ? 1 : 0);
    int c = asText(a).compare(asText(b));
    return c < 0 ? -1 : (c > 0 ? 1 : 0);
  }

  // POSIX extended regular expressions, matched anywhere in the subject.
  bool matches(const std::string& subject, const std::string& pattern) {
    regex_t re;
    if (regcomp(&re, pattern.c_str(), REG_EXTENDED | REG_NOSUB) != 0) fail("bad regular expression '" + pattern + "'");
    bool found = regexec(&re, subject.c_str(), 0, nullptr, 0) == 0;
    regfree(&re);
    return found;
  }

  ExpressionValue parsePrimary() {
    skipSpace();
    if (pos_ >= text_.size()) fail("expression ends where a value was expected");
    char c = text_[pos_];
    if (c == '(') {
      ++pos_;
      ExpressionValue v = parseOr();
      if (!accept(")")) fail("missing ')'");
      return v;
    }
    if (c == '\'' || c == '"') {
      size_t close = text_.find(c, pos_ + 1);
      if (close == std::string_view::npos) fail("unterminated string");
      std::string s(text_.substr(pos_ + 1, close - pos_ - 1));
      pos_ = close + 1;
      return s;
    }
    if (c == '$') return parseVariable();
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+') {
      double d = 0;
      const char* begin = text_.data() + pos_;
      const char* start = *begin == '+' ? begin + 1 : begin;  // from_chars takes no '+'
      auto [end, ec] = std::from_chars(start, text_.data() + text_.size(), d);
      if (ec != std::errc()) fail("malformed number");
      pos_ += size_t(end - begin);
      return d;
    }
    fail("unexpected '" + std::string(1, c) + "'");
  }

  ExpressionValue parseVariable() {
    ++pos_;  // '$'
    bool braced = pos_ < text_.size() && text_[pos_] == '{';
    if (braced) ++pos_;
    size_t start = pos_;
    auto isNameChar = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == ':'; };
    while (pos_ < text_.size() && isNameChar(text_[pos_])) ++pos_;
    std::string_view name = text_.substr(start, pos_ - start);
    if (name.empty()) fail("'$' without a variable name");
    if (braced && !accept("}")) fail("missing '}'");
    std::optional<ExpressionValue> v = lookup_(name);
    return v ? *v : ExpressionValue(std::string());
  }

  std::string_view text_;
  const VariableLookup& lookup_;
  size_t pos_ = 0;
};

}  // namespace

ConditionResult evaluateCondition(std::string_view expression, const VariableLookup& lookup) {
  try {
    return {truthy(Parser(expression, lookup).parseAll()), {}};
  } catch (const SyntaxError& e) {
    return {false, e.message};
  }
}

}  // namespace ribfarm::state
