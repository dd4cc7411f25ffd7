launch:
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: thrower_container
      composable_node:
        - {pkg: gpipm_system_tests, plugin: gpipm_system_tests::Thrower, name: thrower}
