# Compiler options shared by every colibri target (warnings, sanitizers).
add_library(colibri_warnings INTERFACE)
target_compile_options(colibri_warnings INTERFACE -Wall -Wextra)
if(COLIBRI_WARNINGS_AS_ERRORS)
  target_compile_options(colibri_warnings INTERFACE -Werror)
endif()
if(COLIBRI_SANITIZE)
  # GCC 12's -Wmaybe-uninitialized gives false positives inside libstdc++
  # (std::function in <regex>) when the sanitizers instrument the code; the
  # ordinary build keeps the warning.
  target_compile_options(colibri_warnings INTERFACE -Wno-maybe-uninitialized)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
