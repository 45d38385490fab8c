target_sources(pushsim_control PRIVATE model.cpp spatial_inertia_ops.cpp urdf_parser.cpp)
