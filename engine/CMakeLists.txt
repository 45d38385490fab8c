# pushsim_engine: everything that touches Bullet, GL and files.
add_library(pushsim_engine STATIC)
target_include_directories(pushsim_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pushsim_engine
  PUBLIC pushsim_control pushsim_options PkgConfig::BULLET yaml-cpp
  PRIVATE assimp::assimp fcl PkgConfig::EGL PkgConfig::OPENGL PkgConfig::STB Threads::Threads)

foreach(sub world scenario log render hand)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
