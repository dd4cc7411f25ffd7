# Every pattern form, in increasing specificity order except where noted.
/**:
  ros__parameters:
    use_sim_time: false
    rate: 1
    frame: world
/**/sensor:
  ros__parameters:
    rate: 2
    frame: any_sensor
/robot/*:
  ros__parameters:
    rate: 3
/robot/sensor:
  ros__parameters:
    rate: 30.0
    scene: "kitchen_mixed"
    depth_range: [0.3, 2]
    names: [a, 'b c', "3"]
    flags: [true, false]
    counts: [1, 2, -3]
    filter:
      leaf_size: 0.01
      outlier: {k: 8, stddev: 1.5e0}
    quoted_number: '42'
    hex: 0x1F
    empty: []
/*/sensor:
  ros__parameters:
    frame: later_same_rank
sensor:
  ros__parameters:
    rate: 99
