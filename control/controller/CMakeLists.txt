target_sources(pushsim_control PRIVATE controller_registry.cpp param_spec.cpp posture_pd.cpp reference_motion.cpp)
