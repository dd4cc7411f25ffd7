# The parameters gpipm_sim::SimOperator declares (see gpipm/component_parameters.hpp).
class: gpipm_sim::SimOperator
node_name: sim_operator
parameters:
  camera_azimuth:
    type: double
    default: 0.0
    description: "the sensor's azimuth, degrees"
  camera_distance:
    type: double
    default: 0.9
    description: "the sensor's distance, metres"
  camera_elevation:
    type: double
    default: 50.0
    description: "the sensor's elevation, degrees"
  categories:
    type: string_array
    default: []
    description: "categories of a generated world (equal shares); empty: all built-in ones"
  keep_in_view:
    type: bool
    default: true
    description: "place generated and isolated objects only where the camera sees them whole"
  objects:
    type: integer
    default: 6
    description: "objects in a generated world"
  pick_radius:
    type: double
    default: 0.08
    description: "an action's target must be this close (m)"
  seed:
    type: integer
    default: 1
    description: "seed of the generated world and of the operator"
  use_sim_time:
    type: bool
    default: false
    description: "follow the /clock topic instead of the system clock"
  world_file:
    type: string
    default: ''
    description: "world YAML; empty: generate from seed"
  world_preset:
    type: string
    default: ''
    description: "evaluation worlds: benign, cluttered, ycb or cluttered_ycb; empty: as before presets"
