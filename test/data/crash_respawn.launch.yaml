# A container whose component crashes a second after it is loaded, respawned twice.
launch:
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: crash_container
      respawn: true
      respawn_delay: 0.2
      respawn_max_retries: 2
      composable_node:
        - pkg: gpipm_system_tests
          plugin: gpipm_system_tests::Crasher
          name: crasher
          param:
            - {name: crash_after, value: 1.0}
