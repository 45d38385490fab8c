target_sources(pushsim_engine PRIVATE input_file.cpp yaml_reader.cpp push_csv.cpp posture_file.cpp scenario_loader.cpp
  file_digests.cpp xml_depth.cpp urdf_input.cpp posture_writer.cpp standing_pose.cpp)
target_sources(pushsim_engine PRIVATE scenario_writer.cpp controller_context.cpp robot_description.cpp)
# the gait section (walk-plan)
target_sources(pushsim_engine PRIVATE gait_section.cpp)
