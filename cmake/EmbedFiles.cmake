# Helpers for the build's -P scripts that embed files into generated C++ sources.

# Sets OUT_VAR to FILE's bytes as the body of a C char array initializer ('\x..',...).
function(embed_file_bytes OUT_VAR FILE)
  file(READ ${FILE} hex HEX)
  string(REGEX REPLACE "(..)" "'\\\\x\\1'," bytes "${hex}")
  set(${OUT_VAR} "${bytes}" PARENT_SCOPE)
endfunction()

# Writes CONTENT to OUTPUT only when it differs, so an unchanged table does not rebuild.
function(write_if_different OUTPUT CONTENT)
  file(WRITE ${OUTPUT}.new "${CONTENT}")
  file(COPY_FILE ${OUTPUT}.new ${OUTPUT} ONLY_IF_DIFFERENT)
  file(REMOVE ${OUTPUT}.new)
endfunction()
