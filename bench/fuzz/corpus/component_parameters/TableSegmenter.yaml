# The parameters gpipm_perception::TableSegmenter declares (see gpipm/component_parameters.hpp).
class: gpipm_perception::TableSegmenter
node_name: table_segmenter
parameters:
  cluster.max_points:
    type: integer
    default: 500000
    description: "largest object, in points of the input cloud"
  cluster.min_points:
    type: integer
    default: 300
    min: 1
    description: "smallest object, in points of the input cloud"
  cluster.tolerance:
    type: double
    default: 0.02
    description: "Euclidean clustering distance, metres"
  convexity.concavity_tolerance_deg:
    type: double
    default: 15.0
    description: "a joint more concave than this separates"
  convexity.min_segment_fraction:
    type: double
    default: 0.1
    min: 0
    max: 1
    description: "a patch with less than this share of its cluster stays with the largest patch"
  convexity.min_segment_supervoxels:
    type: integer
    default: 10
    description: "smaller patches merge into a neighbour"
  convexity.seed_resolution:
    type: double
    default: 0.04
    description: "supervoxel seed spacing, metres"
  convexity.split:
    type: bool
    default: true
    description: "split clusters where the surface turns concave (stacked or touching objects)"
  convexity.voxel_resolution:
    type: double
    default: 0.0075
    description: "supervoxel voxel size, metres"
  edges.baseline:
    type: double
    default: 0.008
    description: "span a concave crease or a fold is measured over, metres"
  edges.concavity_tolerance_deg:
    type: double
    default: 20.0
    description: "a concave crease bending more than this separates, degrees"
  edges.depth_jump:
    type: double
    default: 0.02
    description: "neighbours further apart than this times their depth are not joined"
  edges.enabled:
    type: bool
    default: true
    description: "organized clouds: segment in image space where the surface breaks (off: clusters)"
  edges.fold_angle_deg:
    type: double
    default: 120.0
    min: 0
    max: 180
    description: "any turn of the normals beyond this separates, degrees"
  edges.min_crease_depth:
    type: double
    default: 0.0
    description: "a crease shallower than this (metres behind its chord) is ignored"
  edges.min_region_pixels:
    type: integer
    default: 300
    min: 1
    description: "smaller regions join a neighbour instead of standing alone"
  edges.smoothing_pixels:
    type: integer
    default: 1
    description: "half-width of the box points are averaged over, pixels"
  object.max_height:
    type: double
    default: 0.5
    description: "and end this far above it, metres"
  object.min_height:
    type: double
    default: 0.005
    min: 0
    description: "objects start this far above the table, metres"
  plane.distance:
    type: double
    default: 0.01
    description: "RANSAC inlier distance of the table, metres"
  plane.max_angle_deg:
    type: double
    default: 14.896902126986271
    min: 0
    max: 90
    description: "largest angle between the table and plane.normal, degrees"
  plane.max_iterations:
    type: integer
    default: 200
    min: 1
    description: "RANSAC iterations for the table plane"
  plane.min_fraction:
    type: double
    default: 0.2
    min: 0
    max: 1
    description: "share of the workspace points the table must hold"
  plane.normal:
    type: double_array
    default: []
    description: "expected table normal [x, y, z] in workspace.frame; [] accepts any orientation"
  use_sim_time:
    type: bool
    default: false
    description: "follow the /clock topic instead of the system clock"
  voxel_size:
    type: double
    default: 0.005
    min: 0
    description: "voxel grid leaf, metres (0 = off)"
  workspace.frame:
    type: string
    default: ''
    description: "frame of the workspace box, looked up on /tf for each cloud; empty: the cloud's own frame"
  workspace.max:
    type: double_array
    default: [1.0, 1.0, 2.0]
    description: "upper corner of the workspace box [x, y, z], metres, in workspace.frame"
  workspace.min:
    type: double_array
    default: [-1.0, -1.0, 0.20000000298023224]
    description: "lower corner of the workspace box [x, y, z], metres, in workspace.frame"
