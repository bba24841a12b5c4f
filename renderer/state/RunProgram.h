#pragma once
// The RunProgram procedural protocol (RISpec 3.2 section 5.7): the program gets one line
// "detail args\n" on its standard input and answers with RIB on its standard output,
// ended by a '\377' byte (or by exiting).
#include <cstddef>
#include <string>

namespace ribfarm::state {

struct ProgramOutput {
  std::string rib;
  std::string error;  // non-empty: the program could not be run or failed
};

// `program` is the program name (looked up on PATH) followed by its own arguments,
// separated by blanks. Output beyond `maxBytes` is an error.
ProgramOutput runProgramProcedural(const std::string& program, double detail, const std::string& args,
                                   size_t maxBytes);

}  // namespace ribfarm::state
