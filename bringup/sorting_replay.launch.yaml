# Replays a recorded sorting session through perception, classification, the scene model and a coordinator that
# only follows (decides on every scene state, triggers and executes nothing), and records what it decided. Play the
# session's views and actions into it, then compare the decisions:
#   gpipm launch bringup/sorting_replay.launch.yaml model:=M codebook:=C record:=replay.mcap &
#   gpipm bag play session.mcap --topic /sensor/points --topic /tf_static --topic /tf --topic /sim/action \
#     --topic /sim/result
# (/tf: where the arm's camera was for a look-again view.)
#   gpipm sort compare session.mcap replay.mcap
# The model, codebook and parameters must be those of the session (its recording holds the launch and parameter
# files as attachments: gpipm bag info lists them).
launch:
  - arg: {name: model, description: "the session's classifier model"}
  - arg: {name: codebook, description: "the session's codebook"}
  - arg: {name: policy, default: "gp_ipm", description: "the session's policy"}
  - arg: {name: threshold, default: "0.8", description: "the session's confidence threshold"}
  - arg: {name: looks, default: "1", description: "the session's looks again per object (its max_looks)"}
  - arg: {name: record, default: "replay.mcap", description: "MCAP file of the replay's decisions"}
  - node_container:
      pkg: gpipm_container
      exec: component_container_mt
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
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: sorting_container
      namespace: ""
      composable_node:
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
        - pkg: gpipm_sorting
          plugin: gpipm_sorting::SortingCoordinator
          name: sorting_coordinator
          namespace: /replay
          param:
            - {name: mode, value: follow}
            - {name: policy, value: "$(var policy)"}
            - {name: confidence_threshold, value: "$(var threshold)"}
            - {name: max_looks, value: "$(var looks)"}
          remap:
            - {from: action, to: /replay/action}
            - {from: result, to: /sim/result}
            - {from: state, to: /scene/state}
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: recorder_container
      namespace: ""
      composable_node:
        - pkg: gpipm_bag
          plugin: gpipm_bag::BagRecorder
          name: recorder
          param:
            - {name: output, value: "$(var record)"}
            - {name: regex, value: "^/(replay|perception|scene)/"}
