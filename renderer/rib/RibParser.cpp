#include "renderer/rib/RibParser.h"

namespace ribfarm::rib {

void RibParser::finish() {
  lexer_.finish();
  if (!lexer_.stopped()) assembler_.finish();
}

}  // namespace ribfarm::rib
