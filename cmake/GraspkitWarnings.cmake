# One place for the warning set, so every target (plugins and tests included) is held to it.
add_library(graspkit_warnings INTERFACE)
target_compile_options(graspkit_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(GRASPKIT_WERROR)
  target_compile_options(graspkit_warnings INTERFACE -Werror)
endif()
