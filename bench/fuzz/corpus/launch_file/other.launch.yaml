launch:
  - arg: {name: robot_ns}
  - arg: {name: speed, default: "1"}
  - arg: {name: unused, default: "$(env GPIPM_TEST_UNSET_VARIABLE fallback)"}
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: arm_container
      namespace: $(var robot_ns)
      required: false
      composable_node:
        - pkg: gpipm_sorting
          plugin: gpipm_sorting::Coordinator
          name: coordinator
          param:
            - from: config/sim.params.yaml
            - {name: speed, value: $(var speed)}
