# Six mistakes that used to print a plan and exit 0; gpipm launch --print must name every one.
launch:
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: bad_container
      composable_node:
        - {pkg: gpipm_perception, plugin: gpipm_perception::NoSuchClass, name: a}
        - {pkg: nosuch_package, plugin: nosuch_package::X, name: b}
        - pkg: gpipm_perception
          plugin: gpipm_perception::PcdPublisher
          name: pub
          param:
            - {name: rate, value: fast}
            - {name: rat, value: 3.0}
            - {from: bad_plan.params.yaml}
          remap:
            - {from: cloud, to: "a b"}
