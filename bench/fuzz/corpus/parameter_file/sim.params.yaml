/sensor:
  ros__parameters:
    rate: 15.0
    rat: 10
    scene: kitchen_mixed
