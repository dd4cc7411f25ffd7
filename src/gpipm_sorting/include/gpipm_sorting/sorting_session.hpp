#pragma once
// One sorting session on the simulated table without DDS: the SortingLoop (sorting_loop.hpp) driven with the
// simulated camera and operator: look (render), recognise, update the scene model, let the loop's policy choose,
// execute it (sort, isolate, or look again from another viewpoint), until the loop ends it (the table seen empty
// twice, or the cycle limit). The evaluation runs many of these; the SortingCoordinator component drives the same
// loop over DDS.
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "gpipm_scene/scene_parameters.hpp"
#include "gpipm_sim/world.hpp"
#include "gpipm_sorting/policy.hpp"
#include "gpipm_sorting/recogniser.hpp"

namespace gpipm::sorting {

struct SessionOptions {
  int max_cycles = 40;
  PolicyOptions policy;
  double pick_radius = 0.08;  // the operator grasps the object within this distance of the track's position
  bool noise = true;
  double camera_distance = 0.9, camera_elevation = 50, camera_azimuth = 0;
  scene::SceneParameters scene;
  std::uint64_t seed = 1;
  // Per cycle after the first, the chance that someone moves a random object before the camera looks, without
  // telling the robot: the scene model should report it as an unexpected change.
  double disturb_rate = 0.0;
  // The simulated operator refuses to sort an object into a wrong bin and names its category; the robot learns
  // from it (session_learning.hpp). Off: every sort the robot chooses is executed.
  bool operator_corrects = false;
};

struct CycleRecord {
  int cycle = 0;
  std::size_t segmented = 0;       // objects the segmentation found
  std::size_t tracks = 0;          // objects on the table as the scene model holds them
  Decision decision;
  bool executed = false;           // the operator accepted the action
  std::string outcome;             // what happened, or why it was refused
  int object_id = 0;               // the world object acted on (0: none)
  std::string true_category;       // its category (ground truth, for the evaluation only)
  bool scanned_object = false;     // it is a YCB scan, not a parametric model (ground truth)
  int segment_objects = 0;         // world objects in the track's segment of this view (ground truth; 2+: merged)
  std::string bin;                 // sort: the bin it went to
  bool correct = false;            // sort: bin == true category
  std::vector<StageTime> stages;   // render, segment, describe, classify, scene, policy
  double perception_ms = 0;        // from the observation to the chosen action
  std::vector<double> confidences;  // of every track on the table, this cycle
  double acted_confidence = std::numeric_limits<double>::quiet_NaN();  // of the track acted on (NaN: none)
  int disturbed_object = 0;        // moved unannounced before this cycle's view (0: none)
  std::vector<std::string> unexpected_changes;  // what the scene model reported this cycle
  bool operator_label = false;     // sort: the bin is the operator's earlier correction, not the classifier's
  std::string corrected_to;        // the category the operator named refusing this sort (empty: no correction)
  std::string learnt;              // what the robot learnt from that correction
  std::string viewpoint;           // where the camera looked from: home, or look-again (after a look action)
};

struct SessionResult {
  std::string policy;
  std::string world;
  std::size_t objects = 0;   // on the table at the start
  std::size_t correct = 0;   // sorted into their category's bin
  std::size_t wrong = 0;     // sorted into another bin
  std::size_t set_aside = 0; // put into the open set's "unknown" bin (neither right nor wrong)
  std::size_t left = 0;      // still on the table at the end
  int investigations = 0;     // isolations done
  int looks = 0;              // look-again actions done
  int corrections = 0;         // sorts the operator refused naming the right category
  int views_learnt = 0;        // of which the GP was updated with the view
  int disturbances = 0;        // unannounced moves made (SessionOptions::disturb_rate)
  int disturbances_detected = 0;  // of which the scene model reported a change where the object was or went
  int false_alarms = 0;        // unexpected changes reported anywhere else
  std::vector<CycleRecord> cycles;
  // Actions of any kind chosen (sorts, isolations, looks, refused ones too), and per object on the table.
  int actions() const;
  double actions_per_object() const { return objects ? actions() / static_cast<double>(objects) : 0.0; }
  double accuracy() const { return objects ? static_cast<double>(correct) / static_cast<double>(objects) : 0.0; }
};

// `classes` are the bins, parallel to the classifier's probabilities. The world is copied and changed.
SessionResult run_session(sim::World world, const Recogniser& recogniser, std::unique_ptr<Policy> policy,
                          const std::vector<std::string>& classes, const SessionOptions& options);

}  // namespace gpipm::sorting
