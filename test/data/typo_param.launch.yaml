launch:
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: typo_container
      composable_node:
        - pkg: gpipm_system_tests
          plugin: gpipm_system_tests::Echo
          name: echo
          param:
            - {from: typo.params.yaml}
