# The parameters gpipm_sorting::SceneModel declares (see gpipm/component_parameters.hpp).
class: gpipm_sorting::SceneModel
node_name: scene_model
parameters:
  gate_distance:
    type: double
    default: 0.08
    description: "association gate, metres"
  resolution:
    type: double
    default: 0.01
    description: "voxel edge, metres"
  save_map:
    type: string
    default: ''
    description: "write the octree (.bt) here when unloaded"
  semantic_dir:
    type: string
    default: ''
    description: "write each view's cloud coloured by category here (cycle_NNN.pcd, .png); empty: none"
  semantic_uncertain_below:
    type: double
    default: 0.0
    description: "objects below this confidence are drawn grey in those pictures"
  use_sim_time:
    type: bool
    default: false
    description: "follow the /clock topic instead of the system clock"
  world_frame:
    type: string
    default: world
    description: "frame the scene is kept in"
