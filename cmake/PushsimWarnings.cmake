# Compile options shared by every pushsim target, applied through pushsim_options.
add_library(pushsim_options INTERFACE)
target_compile_options(pushsim_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow
  # the same scenario must give a byte-identical log: no fused multiply-add reordering
  -ffp-contract=off)
# GCC 12 at -O2/-O3 reports -Wrestrict falsely inside std::string concatenation
# (GCC bug 105651); the warning is kept on other compilers
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(pushsim_options INTERFACE -Wno-restrict)
endif()
if(PUSHSIM_WERROR)
  target_compile_options(pushsim_options INTERFACE -Werror)
endif()
string(TOLOWER "${PUSHSIM_SANITIZE}" pushsim_sanitize)
if(pushsim_sanitize STREQUAL "address" OR pushsim_sanitize STREQUAL "on")
  target_compile_options(pushsim_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(pushsim_options INTERFACE -fsanitize=address,undefined)
elseif(pushsim_sanitize STREQUAL "thread")
  target_compile_options(pushsim_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(pushsim_options INTERFACE -fsanitize=thread)
elseif(NOT pushsim_sanitize STREQUAL "off")
  message(FATAL_ERROR "PUSHSIM_SANITIZE: '${PUSHSIM_SANITIZE}' is none of OFF, address, thread")
endif()
target_compile_definitions(pushsim_options INTERFACE
  PUSHSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PUSHSIM_VERSION="${PROJECT_VERSION}")
