# PUSHSIM_FUZZ=ON: libFuzzer targets for the input loaders (fuzz/, scripts/fuzz.sh). Every
# pushsim target is compiled with coverage instrumentation and ASan + UBSan, so that the
# fuzzer sees the branches of the loaders and of what they call; only the fuzz/ programs
# link libFuzzer's main. Clang only: GCC has no libFuzzer.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PUSHSIM_FUZZ needs clang (configure with CXX=clang++-14), not "
                      "${CMAKE_CXX_COMPILER_ID}")
endif()
if(PUSHSIM_SANITIZE)
  message(FATAL_ERROR "PUSHSIM_FUZZ already builds with ASan and UBSan; leave PUSHSIM_SANITIZE off")
endif()
target_compile_options(pushsim_options INTERFACE
  -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer -g)
target_link_options(pushsim_options INTERFACE -fsanitize=address,undefined)
