# pushsim_control: the controller stack. It links Eigen and urdfdom only, so an #include of
# Bullet, GL or ImGui anywhere in control/ fails to build.
add_library(pushsim_control STATIC)
target_include_directories(pushsim_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pushsim_control
  PUBLIC Eigen3::Eigen pushsim_options Threads::Threads
  PRIVATE PkgConfig::URDFDOM ${PUSHSIM_TINYXML})

# each sub-folder adds its sources with target_sources(pushsim_control PRIVATE ...)
foreach(sub model actuator qp hand lqr walking wbc controller)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
