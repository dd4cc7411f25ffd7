launch:
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: crash_container
      composable_node:
        - pkg: gpipm_system_tests
          plugin: gpipm_system_tests::Crasher
          name: crasher
          param:
            - {name: crash_after, value: 1.0}
