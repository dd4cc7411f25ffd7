# The valid plan used by test_launch_description.cpp (line numbers are asserted there).
launch:
  - arg: {name: scene, default: "kitchen_mixed", description: "world to simulate"}
  - arg: {name: rate, default: "30"}
  - let: {name: tag, value: "$(var scene)_2"}
  - node_container:
      pkg: gpipm_container
      exec: component_container_mt
      name: perception
      namespace: ""
      host: robot
      composable_node:
        - {pkg: gpipm_sim, plugin: gpipm_sim::RgbdSensor, name: sensor, namespace: "",
           param: [{from: config/sim.params.yaml}, {name: scene, value: $(var scene)},
                   {name: rate, value: $(var rate)}, {name: label, value: "$(var rate)"},
                   {name: tag, value: $(var tag)}, {name: range, value: [0.5, $(var rate)]},
                   {name: share, value: $(find-pkg-share gpipm_sim)/worlds}],
           remap: [{from: cloud, to: /sensor/points}],
           extra_arg: [{name: use_intra_process_comms, value: true}]}
        - pkg: gpipm_perception
          plugin: gpipm_perception::TableSegmenter
          name: segmenter
          namespace: perception
          remap:
            - {from: cloud, to: /sensor/points}
  - node:
      pkg: gpipm_bag
      exec: record
      name: recorder
      args: "--all -o 'sessions/$(var scene) run'"
      required: false
      respawn: true
      param: [{name: dir, value: $(dirname)}]
  - include:
      file: sub/other.launch.yaml
      arg: [{name: robot_ns, value: arm}, {name: speed, value: $(var rate)}]
