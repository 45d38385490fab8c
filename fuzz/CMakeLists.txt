# libFuzzer programs (PUSHSIM_FUZZ=ON, clang; scripts/fuzz.sh builds and runs them). Each
# compiles the sources its loader needs instead of linking pushsim_engine or pushsim_sweep,
# which would build the renderer, the physics and the runner, none of which a loader calls;
# only the scenario loader needs pushsim_control (its controller registry and model tools).
set(src ${PROJECT_SOURCE_DIR})
set(fuzz_yaml ${src}/engine/scenario/input_file.cpp ${src}/engine/scenario/yaml_reader.cpp)
set(fuzz_sources_scenario ${fuzz_yaml}
  ${src}/engine/scenario/push_csv.cpp ${src}/engine/scenario/posture_file.cpp
  ${src}/engine/scenario/gait_section.cpp ${src}/engine/scenario/file_digests.cpp
  ${src}/engine/scenario/scenario_loader.cpp ${src}/engine/scenario/xml_depth.cpp
  ${src}/engine/scenario/urdf_input.cpp ${src}/engine/scenario/robot_description.cpp
  ${src}/engine/world/push.cpp ${src}/engine/world/random_pushes.cpp ${src}/engine/world/fault.cpp)
set(fuzz_sources_urdf
  ${src}/engine/scenario/urdf_input.cpp ${src}/engine/scenario/xml_depth.cpp
  ${src}/engine/scenario/input_file.cpp ${src}/control/model/urdf_parser.cpp ${src}/control/model/model.cpp
  ${src}/control/model/spatial_inertia_ops.cpp ${src}/control/model/package_lookup.cpp)
set(fuzz_sources_robot_description ${fuzz_sources_scenario})
set(fuzz_sources_push_csv ${src}/engine/scenario/input_file.cpp ${src}/engine/scenario/push_csv.cpp)
set(fuzz_sources_sweep_spec ${fuzz_yaml}
  ${src}/engine/log/csv_writer.cpp ${src}/engine/log/atomic_file.cpp
  ${src}/app/sweep/key_path.cpp ${src}/app/sweep/sweep_spec.cpp)

foreach(name scenario urdf push_csv sweep_spec robot_description)
  add_executable(fuzz_${name} fuzz_${name}.cpp fuzz_workdir.cpp load_${name}_input.cpp
    ${fuzz_sources_${name}})
  target_include_directories(fuzz_${name} PRIVATE ${src})
  target_link_libraries(fuzz_${name} PRIVATE pushsim_options yaml-cpp Eigen3::Eigen)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scenario PRIVATE pushsim_control)
target_link_libraries(fuzz_robot_description PRIVATE pushsim_control)
target_link_libraries(fuzz_urdf PRIVATE PkgConfig::URDFDOM ${PUSHSIM_TINYXML})
