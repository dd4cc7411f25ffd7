# The first demo: a sensor container publishes 640x480 point clouds, a second container receives them over DDS
# and reports rate, size and age. `gpipm launch bringup/cloud_demo.launch.yaml file:=path/to/cloud.pcd`
launch:
  - arg: {name: file, default: "", description: "PCD file to publish; empty: the built-in synthetic tabletop"}
  - arg: {name: rate, default: "15.0", description: "clouds per second"}
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: sensor_container
      namespace: ""
      composable_node:
        - pkg: gpipm_perception
          plugin: gpipm_perception::PcdPublisher
          name: cloud_source
          namespace: /sensor
          param:
            - {from: config/cloud_demo.params.yaml}
            - {name: file, value: "$(var file)"}
            - {name: rate, value: "$(var rate)"}
          remap:
            - {from: cloud, to: /sensor/points}
  - node_container:
      pkg: gpipm_container
      exec: component_container_mt
      name: monitor_container
      namespace: ""
      composable_node:
        - pkg: gpipm_perception
          plugin: gpipm_perception::CloudMonitor
          name: cloud_monitor
          param:
            - {from: config/cloud_demo.params.yaml}
          remap:
            - {from: cloud, to: /sensor/points}
