# Breach: the boundary-module names of the validation scripts (validation/boundaries.sh,
# validation/tank_resolution.sh) and the scene overrides each stands for. Source it; then
# `module_sets NAME` fills the array MODULE_SETS with the --set arguments.
#   dbc, mdbc, ghost  the module with its defaults (mdbc: physics.mdbc_slip = "no-slip-wall";
#                     ghost: physics.ghost_inviscid_velocity = "wall")
#   mdbc_ns           mDBC's classic no-slip, 2 v_wall - v_g in every term (DualSPHysics' NN code)
#   mdbc_nsv          mDBC with free-slip velocities in the inviscid terms, no-slip in the viscous
#   ghost_fs          ghost walls whose inviscid terms see Marrone et al.'s free-slip velocity (the
#                     ghost default until session 24)
#   ghost_wall        ghost walls whose inviscid terms see the wall's own velocity (Adami et al. 2012;
#                     the default since session 24, named for the earlier reports' commands)
module_sets() {
  case $1 in
    mdbc_ns) MODULE_SETS=(--set physics.boundary=mdbc --set physics.mdbc_slip=no-slip) ;;
    mdbc_nsv) MODULE_SETS=(--set physics.boundary=mdbc --set physics.mdbc_slip=no-slip-viscous) ;;
    ghost_fs) MODULE_SETS=(--set physics.boundary=ghost --set physics.ghost_inviscid_velocity=free-slip) ;;
    ghost_wall) MODULE_SETS=(--set physics.boundary=ghost --set physics.ghost_inviscid_velocity=wall) ;;
    *) MODULE_SETS=(--set physics.boundary="$1") ;;
  esac
}
