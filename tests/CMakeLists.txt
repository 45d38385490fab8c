# pushsim_add_test(<name> SOURCES <files...> LIBS <targets...>)
# One executable per tested folder; every TEST becomes its own ctest entry.
# SERIAL: ctest runs the program's tests alone (for tests that drive a real-time app, whose
# scripted timing suffers when other tests load the cores)
# PREFIX: put before every ctest name (the GUI's tests are "gui/...", so `ctest -R gui` runs them)
function(pushsim_add_test name)
  cmake_parse_arguments(ARG "SERIAL" "PREFIX" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main pushsim_options)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  set(serial FALSE)
  if(ARG_SERIAL)
    set(serial TRUE)
  endif()
  # the label names the tested folder's kind: scripts/sanitize.sh runs the "unit" ones under
  # ASan and UBSan (the dynamics, solvers, controllers and loaders, without Bullet or GL)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TEST_PREFIX "${ARG_PREFIX}"
    DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 RUN_SERIAL ${serial} LABELS "${PUSHSIM_TEST_LABEL}")
  set_property(GLOBAL APPEND PROPERTY PUSHSIM_${PUSHSIM_TEST_LABEL}_TESTS ${name})
endfunction()

# the test programs of one label, built by `make pushsim_<label>_tests`
set(pushsim_unit_folders
    control/urdf control/model control/actuator control/qp control/hand control/lqr control/walking
    control/wbc control/controller engine/scenario engine/log fuzz)

foreach(sub
    control/urdf control/model control/actuator control/qp control/hand control/lqr control/walking
    control/wbc
    control/controller engine/world engine/scenario engine/log engine/render engine/hand
    app/runner app/sweep app/cli app/gui integration fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    set(PUSHSIM_TEST_LABEL system)
    if(sub IN_LIST pushsim_unit_folders)
      set(PUSHSIM_TEST_LABEL unit)
    endif()
    add_subdirectory(${sub})
  endif()
endforeach()
get_property(pushsim_unit_tests GLOBAL PROPERTY PUSHSIM_unit_TESTS)
add_custom_target(pushsim_unit_tests DEPENDS ${pushsim_unit_tests})
