# Perception parameters: the TableSegmenter and ObjectDescriber components (any namespace) and `gpipm segment`.
# Camera frame (x right, y down, z forward, metres) unless workspace.frame names a frame on /tf.
# Tuned on the PCL scenes in ../shared/data/scenes/pcl and the mOSD scenes: the box ends at 1.2 m so that the
# furniture behind the milk scene's objects stays out; 2.5 cm clustering keeps a bottle's handle with its bottle.
/**/table_segmenter:
  ros__parameters:
    workspace:
      frame: ""
      min: [-1.0, -1.0, 0.2]
      max: [1.0, 1.0, 1.2]
    voxel_size: 0.005
    plane:
      distance: 0.01
      max_iterations: 200
      normal: []
      max_angle_deg: 15.0
      min_fraction: 0.2
    object:
      min_height: 0.005
      max_height: 0.5
    cluster:
      tolerance: 0.025
      min_points: 300
      max_points: 500000
    convexity:
      split: true
      voxel_resolution: 0.0075
      seed_resolution: 0.04
      concavity_tolerance_deg: 15.0
      min_segment_supervoxels: 10
      min_segment_fraction: 0.1

/**/object_describer:
  ros__parameters:
    codebook: ""
    voxel_size: 0.005
    normal_radius: 0.01
    feature_radius: 0.025
    feature_spacing: 0.0075
    pooling: max
    threads: 2
