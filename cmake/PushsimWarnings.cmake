# Compile options shared by every pushsim target, applied through pushsim_options.
add_library(pushsim_options INTERFACE)
target_compile_options(pushsim_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow
  # the same scenario must give a byte-identical log: no fused multiply-add reordering
  -ffp-contract=off)
if(PUSHSIM_WERROR)
  target_compile_options(pushsim_options INTERFACE -Werror)
endif()
if(PUSHSIM_SANITIZE)
  target_compile_options(pushsim_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(pushsim_options INTERFACE -fsanitize=address,undefined)
endif()
target_compile_definitions(pushsim_options INTERFACE
  PUSHSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PUSHSIM_VERSION="${PROJECT_VERSION}")
