# The parameters gpipm_sim::RgbdSensor declares (see gpipm/component_parameters.hpp).
class: gpipm_sim::RgbdSensor
node_name: rgbd_sensor
parameters:
  azimuth:
    type: double
    default: 0.0
    description: "camera azimuth around the table, degrees"
  distance:
    type: double
    default: 0.9
    description: "camera distance from the table centre, metres"
  elevation:
    type: double
    default: 50.0
    description: "camera elevation above the table plane, degrees"
  frame_id:
    type: string
    default: camera
    description: "frame of the cloud and images"
  look_frame_id:
    type: string
    default: camera_look
    description: "frame of the cloud and images taken from a pose on camera_pose (on /tf at their stamp)"
  noise:
    type: bool
    default: true
    description: "Kinect-like depth noise on (false: exact depth)"
  rate:
    type: double
    default: 0.0
    description: "frames per second; 0: only when triggered"
  seed:
    type: integer
    default: 1
    description: "seed of the noise"
  use_sim_time:
    type: bool
    default: false
    description: "follow the /clock topic instead of the system clock"
  world_frame:
    type: string
    default: world
    description: "frame of the world (table) coordinates"
