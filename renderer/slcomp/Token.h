#pragma once
// One token of shading-language source, as the lexer reads it and the preprocessor passes it
// on. Macro expansion keeps, per token, the names of the macros it came from (its "hide
// set"), so that a macro never expands inside its own expansion.
#include <memory>
#include <string>
#include <vector>

#include "renderer/slcomp/SourceLocation.h"

namespace ribfarm::slcomp {

enum class TokenKind { Identifier, Number, String, Punctuator, EndOfInput };

struct Token {
  TokenKind kind = TokenKind::EndOfInput;
  std::string text;  // strings: the value, escapes resolved; the rest: as written
  SourceLocation where;
  bool startsLine = false;   // the first token of a source line (directives start with '#')
  bool spaceBefore = false;  // white space before it (for # stringizing)
  std::shared_ptr<const std::vector<std::string>> hideSet;

  bool is(std::string_view punctuator) const { return kind == TokenKind::Punctuator && text == punctuator; }
  bool isWord(std::string_view word) const { return kind == TokenKind::Identifier && text == word; }
  bool hides(std::string_view macro) const;
};

}  // namespace ribfarm::slcomp
