#pragma once
// Input bytes as a diagnostic may quote them: a RIB may hold any bytes, and its diagnostics
// go to terminals, logs and job status, where a control character (an ANSI escape) or a
// byte that is not ASCII would act or garble instead of showing what the input held.
#include <string>
#include <string_view>

namespace ribfarm::rib {

// `text` with every byte that is not printable ASCII written as "\xNN" (two upper-case
// hex digits); newlines and tabs stay, since a diagnostic may span lines.
std::string printableText(std::string_view text);

}  // namespace ribfarm::rib
