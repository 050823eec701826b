# Compiler options shared by every colibri target (warnings, sanitizers).
add_library(colibri_warnings INTERFACE)
target_compile_options(colibri_warnings INTERFACE -Wall -Wextra)
if(COLIBRI_WARNINGS_AS_ERRORS)
  target_compile_options(colibri_warnings INTERFACE -Werror)
endif()
if(COLIBRI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
