/sensor:
  ros__parameters:
    rate: [1, fast]
