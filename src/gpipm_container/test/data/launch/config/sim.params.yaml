/**:
  ros__parameters:
    use_sim_time: false
/sensor:
  ros__parameters:
    rate: 15.0
