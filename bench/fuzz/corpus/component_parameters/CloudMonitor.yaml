# The parameters gpipm_perception::CloudMonitor declares (see gpipm/component_parameters.hpp).
class: gpipm_perception::CloudMonitor
node_name: cloud_monitor
parameters:
  report_period:
    type: double
    default: 1.0
    description: "seconds between reports"
  use_sim_time:
    type: bool
    default: false
    description: "follow the /clock topic instead of the system clock"
  validate:
    type: bool
    default: true
    description: "check every cloud's sizes and count finite points"
