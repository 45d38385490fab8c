target_sources(pushsim_control PRIVATE
  model.cpp spatial_inertia_ops.cpp urdf_parser.cpp
  so3.cpp configuration.cpp data.cpp kinematics.cpp dynamics.cpp mass_factorization.cpp
  momentum.cpp contact.cpp gravity_compensation.cpp weight_shift_posture.cpp package_lookup.cpp
  standing_posture.cpp)
target_sources(pushsim_control PRIVATE model_edit.cpp)
