# whole-body control (thesis sec. 5.4.2): the inverse-dynamics QP. Its sources join
# pushsim_control like every other folder (it needs model/, qp/ and walking/, and controller/
# will call it), so the one library keeps the Eigen-only rule for it too.
target_sources(pushsim_control PRIVATE id_qp.cpp joint_stop_bounds.cpp)
