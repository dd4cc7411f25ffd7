# The sensing half of the sorting demo without a coordinator, for test_sorting_system: the test triggers views,
# disturbs the world and watches /scene/state.
launch:
  - arg: {name: model}
  - arg: {name: codebook}
  - arg: {name: world}
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: sim_container
      namespace: ""
      composable_node:
        - pkg: gpipm_sim
          plugin: gpipm_sim::SimOperator
          name: sim_operator
          namespace: /sim
          param:
            - {name: world_file, value: "$(var world)"}
        - pkg: gpipm_sim
          plugin: gpipm_sim::RgbdSensor
          name: rgbd_sensor
          namespace: /sensor
          param:
            - {name: rate, value: 0.0}
          remap:
            - {from: world, to: /sim/world}
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: perception_container
      namespace: ""
      composable_node:
        - pkg: gpipm_perception
          plugin: gpipm_perception::TableSegmenter
          name: table_segmenter
          namespace: /perception
          param:
            - {from: config/perception.params.yaml}
          remap:
            - {from: cloud, to: /sensor/points}
        - pkg: gpipm_perception
          plugin: gpipm_perception::ObjectDescriber
          name: object_describer
          namespace: /perception
          param:
            - {from: config/perception.params.yaml}
            - {name: codebook, value: "$(var codebook)"}
        - pkg: gpipm_learning
          plugin: gpipm_learning::ObjectClassifier
          name: object_classifier
          namespace: /perception
          param:
            - {name: model, value: "$(var model)"}
        - pkg: gpipm_sorting
          plugin: gpipm_sorting::SceneModel
          name: scene_model
          namespace: /scene
          remap:
            - {from: points, to: /sensor/points}
            - {from: objects, to: /perception/objects}
            - {from: hypotheses, to: /perception/hypotheses}
            - {from: action, to: /sim/action}
            - {from: result, to: /sim/result}
