# One place for the warning set, so every target (plugins and tests included) is held to it.
# GRASPKIT_WARNING_FLAGS also goes into the installed package, for out-of-tree plugins.
set(GRASPKIT_WARNING_FLAGS -Wall -Wextra -Wpedantic)
add_library(graspkit_warnings INTERFACE)
target_compile_options(graspkit_warnings INTERFACE ${GRASPKIT_WARNING_FLAGS})
if(GRASPKIT_WERROR)
  target_compile_options(graspkit_warnings INTERFACE -Werror)
endif()
