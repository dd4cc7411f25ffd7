launch:
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: extra_container
      composable_node:
        - pkg: gpipm_system_tests
          plugin: gpipm_system_tests::Echo
          name: echo
          extra_arg: [{name: use_intra_process_comms, value: false}]
