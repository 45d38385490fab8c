# Every dependency comes from a Debian 12 package (scripts/install-deps.sh); nothing is
# downloaded at configure time.
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
# urdfdom's own XML library; the URDF parser reads line numbers and joint order with it
find_library(PUSHSIM_TINYXML NAMES tinyxml REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp REQUIRED)
# FCL (libfcl-dev): the hand's reachability checks only (engine/hand), never in control/
find_package(fcl 0.7 REQUIRED CONFIG)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OPENGL REQUIRED IMPORTED_TARGET opengl)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
if(PUSHSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(PUSHSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
