# Parameters of the first demo (ROS 2 layout).
/sensor/cloud_source:
  ros__parameters:
    frame_id: camera_optical
    reliable: true
    seed: 3
/cloud_monitor:
  ros__parameters:
    report_period: 2.0
    validate: true
