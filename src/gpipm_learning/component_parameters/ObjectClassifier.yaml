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
  unknown_calibration:
    type: string
    default: ''
    description: "GP models, open set: training CSV (with groups) to calibrate the threshold from"
  unknown_quantile:
    type: double
    default: 0.95
    description: "open set: the threshold is this quantile of held-out known views' novelty"
  unknown_sharpness:
    type: double
    default: 8.0
    description: "open set: how fast the unknown probability rises around the threshold"
  unknown_threshold:
    type: double
    default: 0.0
    description: "GP models, open set: novelty above which an object is more likely unknown; 0: off"
  updated_model:
    type: string
    default: ''
    description: "GP models: where the model updated by the operator's labels is saved; empty: MODEL.updated.gpm"
  use_sim_time:
    type: bool
    default: false
    description: "follow the /clock topic instead of the system clock"
