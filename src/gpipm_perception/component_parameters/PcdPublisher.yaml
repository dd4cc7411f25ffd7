# The parameters gpipm_perception::PcdPublisher declares (see gpipm/component_parameters.hpp).
class: gpipm_perception::PcdPublisher
node_name: pcd_publisher
parameters:
  file:
    type: string
    default: ''
    description: "PCD file to publish; empty: synthetic tabletop"
  frame_id:
    type: string
    default: ''
    description: "frame of the cloud; empty: keep the file's"
  rate:
    type: double
    default: 10.0
    max: 1000
    description: "publishing rate in Hz"
  reliable:
    type: bool
    default: true
    description: "reliable (true) or sensor_data QoS (false)"
  seed:
    type: integer
    default: 1
    description: "seed of the synthetic tabletop"
  use_sim_time:
    type: bool
    default: false
    description: "follow the /clock topic instead of the system clock"
