# The interactive sorting demo (thesis chapter 5) on the simulated table: a world of household objects is seen by
# the simulated RGB-D camera, segmented, described and classified (GP, calibrated probabilities); the scene model
# fuses the views; the coordinator sorts the object it is surest of into its bin, or isolates one it is unsure of
# and looks again, until the table is empty. Everything is recorded to `record`. The launch ends when sorting does.
#   gpipm launch bringup/sorting_sim.launch.yaml model:=out/objects.gpm codebook:=out/codebook.txt
launch:
  - arg: {name: model, description: "GP model (gpipm learn train on gpipm sim dataset's descriptors)"}
  - arg: {name: codebook, description: "codebook the model's descriptors were made with"}
  - arg: {name: seed, default: "3", description: "seed of the generated world"}
  - arg: {name: objects, default: "6", description: "objects on the table"}
  - arg: {name: world, default: "", description: "world YAML; empty: generate one from the seed"}
  - arg: {name: policy, default: "gp_ipm", description: "gp_ipm, greedy, random; svm with an SVM model (gpipm learn train --classifier svm)"}
  - arg: {name: threshold, default: "0.8", description: "confidence needed to sort (gp_ipm)"}
  - arg: {name: looks, default: "1", description: "look at an object again from another side at most this often (the policy weighs it against isolating; the arm's camera moves, nothing is touched)"}
  - arg: {name: unknown_threshold, default: "0.0", description: "open set: novelty above which an object is unknown and set aside; 0: off"}
  - arg: {name: unknown_calibration, default: "", description: "open set: the model's training CSV, to calibrate that threshold from (groups held out)"}
  - arg: {name: record, default: "sorting_session.mcap", description: "MCAP file of the session"}
  - arg: {name: record_exclude, default: "^/rosout$", description: "topics (regular expression) the recording leaves out"}
  - arg: {name: map, default: "", description: "write the scene's octree (.bt) here at the end"}
  - arg: {name: pictures, default: "", description: "folder for each view's semantic cloud (PCD + PNG); empty: none"}
  # A person instead of the simulated arm: send the coordinator's actions elsewhere and let
  # `gpipm sort --operator tty --action /sorting/request --result /sorting/answer --forward /sim/action
  #  --forward-result /sim/result` approve each before the arm executes it (or answer it alone, without --forward).
  - arg: {name: action_topic, default: /sim/action, description: "where the coordinator sends its actions"}
  - arg: {name: result_topic, default: /sim/result, description: "where the coordinator expects their results"}
  - arg: {name: action_timeout, default: "20.0", description: "seconds the coordinator waits for a result"}
  - arg: {name: max_pause, default: "120.0", description: "seconds the coordinator waits for a lost input to return"}
  - arg: {name: rounds, default: "1", description: "tables to sort one after the other (a new world from seed + round - 1 each)"}
  # Several hosts: the robot (simulated table, camera, perception), the workstation (classifier, scene model,
  # coordinator) and the server (recorder). Empty runs it here; a name runs it in the network namespace mapped to
  # it (gpipm launch --host NAME=NETNS) or of that name. With hosts on a network, use dds:=network.
  - arg: {name: dds, default: loopback, description: "DDS profile: loopback (one machine) or network (several hosts)"}
  - arg: {name: robot_host, default: "", description: "host of the sensor and perception containers"}
  - arg: {name: workstation_host, default: "", description: "host of the classifier, scene model and coordinator"}
  - arg: {name: server_host, default: "", description: "host of the recorder"}
  - arg: {name: respawn, default: "false", description: "start a container that dies again, with its components (true/false)"}
  - set_env: {name: GPIPM_DDS_PROFILE, value: "$(var dds)"}
  # DDS Security: a keystore from `gpipm security create KEYSTORE launcher sim_container perception_container
  # sorting_container recorder_container` (one enclave per process); empty: plain DDS.
  - arg: {name: keystore, default: "$(env GPIPM_SECURITY_KEYSTORE '')", description: "DDS Security keystore; empty: plain DDS"}
  - set_env: {name: GPIPM_SECURITY_KEYSTORE, value: "$(var keystore)"}
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: sim_container
      namespace: ""
      respawn: "$(var respawn)"
      host: "$(var robot_host)"
      composable_node:
        - pkg: gpipm_sim
          plugin: gpipm_sim::SimOperator
          name: sim_operator
          namespace: /sim
          param:
            - {name: seed, value: "$(var seed)"}
            - {name: objects, value: "$(var objects)"}
            - {name: world_file, value: "$(var world)"}
          remap:
            - {from: new_world, to: /sorting/round}
        - pkg: gpipm_sim
          plugin: gpipm_sim::RgbdSensor
          name: rgbd_sensor
          namespace: /sensor
          param:
            - {name: rate, value: 0.0}
          remap:
            - {from: world, to: /sim/world}
            # Where the arm put the camera for the next frame (LOOK_AGAIN).
            - {from: camera_pose, to: /sim/camera_pose}
  - node_container:
      pkg: gpipm_container
      exec: component_container_mt
      name: perception_container
      namespace: ""
      respawn: "$(var respawn)"
      host: "$(var robot_host)"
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
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: sorting_container
      namespace: ""
      respawn: "$(var respawn)"
      host: "$(var workstation_host)"
      composable_node:
        - pkg: gpipm_learning
          plugin: gpipm_learning::ObjectClassifier
          name: object_classifier
          namespace: /perception
          param:
            - {name: model, value: "$(var model)"}
            - {name: unknown_threshold, value: "$(var unknown_threshold)"}
            - {name: unknown_calibration, value: "$(var unknown_calibration)"}
          # The operator's labels ("n it is a cup" at the tty), as the scene model ties them to a view's object:
          # the GP learns them and saves MODEL.updated.gpm beside the model.
          remap:
            - {from: labelled, to: /scene/labelled}
        - pkg: gpipm_sorting
          plugin: gpipm_sorting::SceneModel
          name: scene_model
          namespace: /scene
          param:
            - {name: save_map, value: "$(var map)"}
            - {name: semantic_dir, value: "$(var pictures)"}
            - {name: semantic_uncertain_below, value: "$(var threshold)"}
          remap:
            - {from: points, to: /sensor/points}
            - {from: objects, to: /perception/objects}
            - {from: hypotheses, to: /perception/hypotheses}
            - {from: action, to: /sim/action}
            - {from: result, to: /sim/result}
            - {from: reset, to: /sorting/round}
            - {from: correction, to: "$(var result_topic)"}
        - pkg: gpipm_sorting
          plugin: gpipm_sorting::SortingCoordinator
          name: sorting_coordinator
          namespace: /sorting
          param:
            - {name: policy, value: "$(var policy)"}
            - {name: confidence_threshold, value: "$(var threshold)"}
            - {name: exit_when_done, value: true}
            - {name: action_timeout, value: "$(var action_timeout)"}
            - {name: max_pause, value: "$(var max_pause)"}
            - {name: rounds, value: "$(var rounds)"}
            - {name: max_looks, value: "$(var looks)"}
            # The cycle pauses while any of these has no publisher (a process or host gone), and resumes after.
            - name: required_publishers
              value: [/sensor/points, /perception/objects, /perception/descriptors, /perception/hypotheses,
                      /scene/state, "$(var result_topic)"]
          remap:
            - {from: trigger, to: /sensor/trigger}
            - {from: action, to: "$(var action_topic)"}
            - {from: result, to: "$(var result_topic)"}
            - {from: state, to: /scene/state}
  - node_container:
      pkg: gpipm_container
      exec: component_container
      name: recorder_container
      namespace: ""
      respawn: "$(var respawn)"
      host: "$(var server_host)"
      composable_node:
        - pkg: gpipm_bag
          plugin: gpipm_bag::BagRecorder
          name: recorder
          param:
            - {name: output, value: "$(var record)"}
            - {name: exclude, value: "$(var record_exclude)"}
            # The session's own description goes into the recording (paths from the workspace root).
            - {name: attach, value: [bringup/sorting_sim.launch.yaml, config/perception.params.yaml]}
