# A launch file with a misspelled key on line 9 ("plgin").
launch:
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: bad_container
      composable_node:
        - pkg: gpipm_system_tests
          plgin: gpipm_system_tests::Echo
          name: echo
