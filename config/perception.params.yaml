# Perception parameters: the TableSegmenter and ObjectDescriber components (any namespace) and `gpipm segment`.
# Camera frame (x right, y down, z forward, metres) unless workspace.frame names a frame on /tf.
# Tuned on the PCL scenes in ../shared/data/scenes/pcl and the mOSD scenes: the box ends at 1.2 m so that the
# furniture behind the milk scene's objects stays out; 2.5 cm clustering keeps a bottle's handle with its bottle.
/**/table_segmenter:
  ros__parameters:
    # metres, in workspace.frame: what the camera sees beyond this box (furniture, walls, the floor) is not looked at.
    workspace:
      frame: ""
      min: [-1.0, -1.0, 0.2]
      max: [1.0, 1.0, 1.2]
    # metres: the grid the table is fitted on and objects are described on; 5 mm keeps a 3 cm object at 6 cells across.
    voxel_size: 0.005
    plane:
      # metres: a table point lies this close to the plane; 1 cm is a Kinect's noise at 1.5 m plus a tablecloth.
      distance: 0.01
      max_iterations: 200
      # [x, y, z] in workspace.frame when the table's orientation is known (a calibrated camera): then a wall or a
      # box side cannot be taken for it; [] accepts any plane.
      normal: []
      max_angle_deg: 15.0
      # share of the workspace points the table must hold: RANSAC finds some plane in any cloud.
      min_fraction: 0.2
    object:
      # metres above the table: 5 mm keeps a lying sheet of card, and leaves the plane's noise out.
      min_height: 0.005
      max_height: 0.5
    cluster:
      # metres (unorganized clouds only): 2.5 cm keeps a bottle's handle with its bottle where depth is missing.
      tolerance: 0.025
      # points of the input cloud: about what a 4 cm cube shows at 1.5 m; smaller specks are not objects.
      min_points: 300
      max_points: 500000
    # Organized clouds (a depth camera's 640x480, one point per pixel) are segmented in image space: neighbouring pixels
    # above the table are joined unless the depth jumps, the surface creases concavely, or it folds back (a rim).
    # On the 51 mOSD scenes (bench/perception/clutter_run.sh): recall 0.93, precision 0.94, 27 ms per scene, against
    # 0.88 / 1.00, 35 ms for the clusters below; it splits off what mOSD labels as parts (a cup's inside, a pot's
    # handles) and separates touching objects (sort evaluate, 10 worlds: 86.4 % in the right bin against 78.0 %).
    edges:
      enabled: true
      # 3x3 average of the points: more smoothing blurs the narrow side faces of stacked flat boxes.
      smoothing_pixels: 1
      # metres per metre of depth: 2 cm at 1 m, about seven of a Kinect's depth steps there.
      depth_jump: 0.02
      # metres: the span a crease is measured over (and 3x it); about a box edge's rounding plus the sensor's blur.
      baseline: 0.008
      # degrees: box-on-box and box-beside-box creases are ~90; a cup's or bowl's inside bends less than 20.
      concavity_tolerance_deg: 20.0
      # degrees: normals this far apart across the baseline are a rim between an outside and an inside.
      fold_angle_deg: 120.0
      # metres behind the chord a crease must reach to count (0 = any depth; 2 mm ignores lids' rims, but misses
      # some thin boxes: recall 0.89, precision 1.00).
      min_crease_depth: 0.0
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
