# The parameters gpipm_perception::ObjectDescriber declares (see gpipm/component_parameters.hpp).
class: gpipm_perception::ObjectDescriber
node_name: object_describer
parameters:
  codebook:
    type: string
    description: "codebook file (gpipm segment --learn-codebook); required"
  feature_radius:
    type: double
    default: 0.025
    description: "FPFH neighbourhood radius, metres"
  feature_spacing:
    type: double
    default: 0.0075
    description: "one FPFH per cell of this size, metres (0 = at every point)"
  normal_radius:
    type: double
    default: 0.01
    description: "neighbourhood radius of the surface normals, metres"
  pooling:
    type: string
    default: max
    description: "max (the thesis's) or sum pooling of the word assignments"
  threads:
    type: integer
    default: 2
    description: "OpenMP threads (0 = all cores)"
  use_sim_time:
    type: bool
    default: false
    description: "follow the /clock topic instead of the system clock"
  voxel_size:
    type: double
    default: 0.005
    description: "voxel grid applied to each object's points before FPFH (0 = off)"
