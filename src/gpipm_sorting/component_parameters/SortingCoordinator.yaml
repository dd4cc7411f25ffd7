# The parameters gpipm_sorting::SortingCoordinator declares (see gpipm/component_parameters.hpp).
class: gpipm_sorting::SortingCoordinator
node_name: sorting_coordinator
parameters:
  action_timeout:
    type: double
    default: 20.0
    description: "seconds to wait for an action's result"
  confidence_threshold:
    type: double
    default: 0.8
    description: "sort only above this confidence (gp_ipm, svm)"
  exit_when_done:
    type: bool
    default: false
    description: "shut the process down when finished"
  max_cycles:
    type: integer
    default: 40
    description: "stop after this many cycles of a round"
  max_investigations:
    type: integer
    default: 2
    description: "isolate an object at most this often"
  max_looks:
    type: integer
    default: 1
    description: "look at an object again from another side at most this often (gp_ipm, svm; the arm's camera moves, nothing is touched; 0: never)"
  max_pause:
    type: double
    default: 120.0
    description: "seconds to wait for a missing required publisher before the session ends"
  max_retries:
    type: integer
    default: 3
    description: "view requests per cycle beyond the first"
  mode:
    type: string
    default: drive
    description: "drive: run the cycles; follow: decide on every scene state without triggering or waiting (replaying a recorded session)"
  observation_timeout:
    type: double
    default: 20.0
    description: "seconds to wait for the scene state of a view"
  policy:
    type: string
    default: gp_ipm
    description: "gp_ipm, svm, greedy or random"
  required_publishers:
    type: string_array
    default: []
    description: "topics that must have a publisher somewhere on the network, else the cycle pauses (empty: state and result)"
  resume_grace:
    type: double
    default: 1.5
    description: "seconds the required publishers must be back before a paused cycle resumes (the other hosts, such as a recorder's, find a rejoined host at its next discovery announcement, up to one SPDP interval later)"
  retrigger_after:
    type: double
    default: 4.0
    description: "seconds without a scene state before the view is requested again"
  round_delay:
    type: double
    default: 0.5
    description: "seconds between announcing a new round and its first view"
  rounds:
    type: integer
    default: 1
    description: "tables to sort, one after the other"
  seed:
    type: integer
    default: 1
    description: "seed of the random policy"
  start_delay:
    type: double
    default: 2.0
    description: "seconds before the first cycle (discovery settles)"
  use_sim_time:
    type: bool
    default: false
    description: "follow the /clock topic instead of the system clock"
