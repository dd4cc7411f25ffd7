# The perception chain of test_perception_system: a scene published by PcdPublisher, segmented and described.
launch:
  - arg: {name: scene, description: "PCD file to publish"}
  - arg: {name: codebook, description: "codebook file"}
  - arg: {name: params, description: "perception params file"}
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: perception_container
      composable_node:
        - pkg: gpipm_perception
          plugin: gpipm_perception::PcdPublisher
          name: scene_source
          namespace: /perception
          param:
            - {name: file, value: "$(var scene)"}
            - {name: rate, value: 2.0}
          remap:
            - {from: cloud, to: /perception/points}
        - pkg: gpipm_perception
          plugin: gpipm_perception::TableSegmenter
          name: table_segmenter
          namespace: /perception
          param:
            - {from: "$(var params)"}
          remap:
            - {from: cloud, to: /perception/points}
        - pkg: gpipm_perception
          plugin: gpipm_perception::ObjectDescriber
          name: object_describer
          namespace: /perception
          param:
            - {from: "$(var params)"}
            - {name: codebook, value: "$(var codebook)"}
