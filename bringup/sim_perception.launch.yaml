# The simulated table seen by the simulated RGB-D camera and segmented: SimOperator owns a world generated from
# `seed` (or read from `world`), RgbdSensor renders it at `rate` Hz, TableSegmenter finds the objects.
#   gpipm launch bringup/sim_perception.launch.yaml seed:=3 objects:=8
launch:
  - arg: {name: seed, default: "1", description: "seed of the generated world"}
  - arg: {name: objects, default: "6", description: "objects on the table"}
  - arg: {name: world, default: "", description: "world YAML file; empty: generate one from the seed"}
  - arg: {name: rate, default: "2.0", description: "camera frames per second (0: only when triggered)"}
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: sim_container
      namespace: ""
      composable_node:
        - pkg: gpipm_sim
          plugin: gpipm_sim::SimOperator
          name: sim_operator
          namespace: /sim
          param:
            - {name: seed, value: "$(var seed)"}
            - {name: objects, value: "$(var objects)"}
            - {name: world_file, value: "$(var world)"}
          remap:
            - {from: world, to: /sim/world}
        - pkg: gpipm_sim
          plugin: gpipm_sim::RgbdSensor
          name: rgbd_sensor
          namespace: /sensor
          param:
            - {name: rate, value: "$(var rate)"}
          remap:
            - {from: world, to: /sim/world}
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: perception_container
      namespace: ""
      composable_node:
        - pkg: gpipm_perception
          plugin: gpipm_perception::TableSegmenter
          name: table_segmenter
          namespace: /perception
          param:
            - {from: config/perception.params.yaml}
          remap:
            - {from: cloud, to: /sensor/points}
