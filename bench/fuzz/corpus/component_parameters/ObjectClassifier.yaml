# The parameters gpipm_learning::ObjectClassifier declares (see gpipm/component_parameters.hpp).
class: gpipm_learning::ObjectClassifier
node_name: object_classifier
parameters:
  model:
    type: string
    description: "model file written by `gpipm learn train` (GP or SVM)"
  probabilities:
    type: string
    default: mean
    description: "GP models: mean (softmax of the latent mean, well calibrated) or monte_carlo"
  samples:
    type: integer
    default: 1000
    description: "GP models: Monte Carlo samples over the latent posterior per object"
  seed:
    type: integer
    default: 20160
    description: "GP models: Monte Carlo seed"
  use_sim_time:
    type: bool
    default: false
    description: "follow the /clock topic instead of the system clock"
