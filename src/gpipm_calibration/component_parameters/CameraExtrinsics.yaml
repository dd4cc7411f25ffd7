# The parameters gpipm_calibration::CameraExtrinsics declares (see gpipm/component_parameters.hpp).
class: gpipm_calibration::CameraExtrinsics
node_name: camera_extrinsics
parameters:
  chain:
    type: string
    default: ''
    read_only: true
    description: "pan/tilt head chain YAML: camera transforms on /tf from joint_states"
  child_frame:
    type: string
    default: ''
    read_only: true
    description: "handeye only: child frame (default camera)"
  handeye:
    type: string
    default: ''
    read_only: true
    description: "hand-eye result YAML: its transform once on /tf_static"
  parent_frame:
    type: string
    default: ''
    read_only: true
    description: "handeye only: parent frame (default ee or base, by the setup in the file)"
  use_sim_time:
    type: bool
    default: false
    description: "follow the /clock topic instead of the system clock"
