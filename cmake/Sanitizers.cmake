# RIBFARM_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer for the whole build; any
# report aborts the process, so a test that triggers one fails.
if(RIBFARM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
