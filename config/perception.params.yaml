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
    # Organized clouds (a depth camera's 640x480, one point per pixel) can be segmented in image space: neighbouring
    # pixels above the table are joined unless the depth jumps, the surface creases concavely, or it folds back (a rim).
    # On the 51 mOSD scenes (bench/perception/clutter_run.sh) it scores recall 0.93, precision 0.94 at 25 ms, against
    # 0.88 / 1.00 at 35 ms for the clusters below, because it splits off what mOSD labels as parts (a cup's inside, a
    # pot's handles); on stacked flat boxes it merges more, and a robot wants a mug whole. Off until it wins on boxes.
    edges:
      enabled: false
      # 3x3 average of the points: more smoothing blurs the narrow side faces of stacked flat boxes.
      smoothing_pixels: 1
      # metres per metre of depth: 2 cm at 1 m, about ten times a Kinect's depth step there.
      depth_jump: 0.02
      # metres: the span a crease is measured over (and 3x it); about a box edge's rounding plus the sensor's blur.
      baseline: 0.008
      # degrees: box-on-box and box-beside-box creases are ~90; a cup's or bowl's inside bends less than 20.
      concavity_tolerance_deg: 20.0
      # degrees: normals this far apart across the baseline are a rim between an outside and an inside.
      fold_angle_deg: 120.0
      # pixels: smaller regions (crease bands, specks) join the neighbour they touch; 300 keeps a pot's handle.
      min_region_pixels: 300
    # Unorganized clouds (or edges.enabled false): Euclidean clusters split where they turn concave.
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
