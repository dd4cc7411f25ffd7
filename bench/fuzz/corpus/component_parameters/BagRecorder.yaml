# The parameters gpipm_bag::BagRecorder declares (see gpipm/component_parameters.hpp).
class: gpipm_bag::BagRecorder
node_name: bag_recorder
parameters:
  attach:
    type: string_array
    default: []
    description: "files stored in the recording"
  compression:
    type: string
    default: zstd
    description: "zstd, lz4 or none"
  exclude:
    type: string
    default: ''
    description: "leave out the topics matching this regex"
  output:
    type: string
    default: session.mcap
    description: "the MCAP file (the first, when splitting)"
  regex:
    type: string
    default: ''
    description: "record the topics matching this regex"
  split_duration_s:
    type: double
    default: 0.0
    description: "0: no split"
  split_size_mb:
    type: double
    default: 0.0
    description: "0: no split"
  topics:
    type: string_array
    default: []
    description: "topics to record; empty: every topic discovered"
  use_sim_time:
    type: bool
    default: false
    description: "follow the /clock topic instead of the system clock"
