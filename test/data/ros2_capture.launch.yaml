# test_ros2_interop: a real camera's recording (rosbag2 MCAP) played into the table segmenter, with the topic name
# the camera driver used.
launch:
  - arg: {name: params, description: "perception params file"}
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: capture_container
      composable_node:
        - pkg: gpipm_perception
          plugin: gpipm_perception::TableSegmenter
          name: table_segmenter
          namespace: /perception
          param:
            - {from: "$(var params)"}
          remap:
            - {from: cloud, to: /camera/depth_registered/points}
