#include "renderer/rib/Request.h"

namespace ribfarm::rib {

size_t Parameter::size() const {
  return std::visit([](const auto& v) { return v.size(); }, value);
}

const Parameter* Request::param(std::string_view name) const {
  for (const auto& p : params)
    if (p.name == name) return &p;
  return nullptr;
}

std::string sourceMarker(const std::string& file, int64_t line) {
  std::string text = std::string(kSourceMarker) + std::to_string(line);
  if (file.empty()) return text;
  text += " \"";
  for (char c : file) {
    if (c == '"' || c == '\\') text += '\\';
    if (c == '\n') text += "\\n";  // a comment ends at a newline
    else text += c;
  }
  return text + "\"";
}

std::optional<SourceLocation> parseSourceMarker(std::string_view text) {
  if (text.substr(0, kSourceMarker.size()) != kSourceMarker) return std::nullopt;
  text.remove_prefix(kSourceMarker.size());
  SourceLocation where;
  size_t i = 0;
  while (i < text.size() && text[i] >= '0' && text[i] <= '9' && i < 18) where.line = where.line * 10 + (text[i++] - '0');
  if (i == 0 || where.line < 1) return std::nullopt;
  if (i == text.size()) return where;  // the file named before
  if (i + 2 > text.size() || text[i] != ' ' || text[i + 1] != '"') return std::nullopt;
  for (i += 2; i < text.size() && text[i] != '"'; ++i) {
    if (text[i] == '\\' && i + 1 < text.size()) {
      ++i;
      where.file += text[i] == 'n' ? '\n' : text[i];
    } else {
      where.file += text[i];
    }
  }
  if (i + 1 != text.size()) return std::nullopt;  // the closing quote ends the marker
  return where;
}

}  // namespace ribfarm::rib
