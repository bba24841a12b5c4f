# libribfarm_slcomp: the shading-language compiler (preprocessor, parser, checker and the
# compiled form), used by ribslc and by the renderer's shader binding.
add_library(ribfarm_slcomp STATIC
  BuiltinSignatures.cpp
  Checker.cpp
  CompiledShader.cpp
  Compiler.cpp
  CompileDiagnostics.cpp
  Lexer.cpp
  Parser.cpp
  Preprocessor.cpp
  ShaderInterface.cpp
  Type.cpp
)
target_link_libraries(ribfarm_slcomp PUBLIC fmt::fmt PRIVATE PkgConfig::SODIUM)
ribfarm_warnings(ribfarm_slcomp)
