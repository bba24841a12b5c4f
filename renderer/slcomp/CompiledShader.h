#pragma once
// The compiled form ribslc writes (NAME.rso): the shader's source after preprocessing and
// checking, self-contained (no #include left, every macro expanded), with #line markers so
// messages still name the original files, behind a versioned header and the BLAKE2b-256
// hash of the body. The runtime builds its batched code from it when it loads the shader;
// the hash names the shader in caches and on the farm.
#include <optional>
#include <string>
#include <string_view>

namespace ribfarm::slcomp {

struct Compilation;

inline constexpr int kCompiledFormat = 1;
inline constexpr std::string_view kCompiledExtension = ".rso";

// The compiled text of a compilation without errors.
std::string compiledText(const Compilation& c);
// Whether `text` starts as a compiled shader does.
bool isCompiledText(std::string_view text);
// For compiled text: nullopt when its format and hash are right, else what is wrong.
std::optional<std::string> compiledTextProblem(std::string_view text);
// The content hash of a compiled text (its header's), or empty.
std::string compiledHash(std::string_view text);

}  // namespace ribfarm::slcomp
