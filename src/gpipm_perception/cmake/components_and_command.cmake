# The TableSegmenter and ObjectDescriber components, the `gpipm segment` command (lib/gpipm_perception/gpipm-segment)
# and the library parts they share with it. Kept apart from the library's own list; included at the end of
# CMakeLists.txt.
target_sources(gpipm_perception PRIVATE src/object_description.cpp src/segmentation_message.cpp)

# Parameter names, defaults and descriptions, declared the same way by the components, the command and other
# packages' tools (gpipm sim dataset); exported as gpipm_perception::gpipm_perception_parameters.
add_library(gpipm_perception_parameters SHARED src/components/perception_parameters.cpp)
target_link_libraries(gpipm_perception_parameters PUBLIC gpipm_perception gpipm_runtime::gpipm_runtime)
install(TARGETS gpipm_perception_parameters EXPORT gpipm_perceptionTargets LIBRARY DESTINATION lib)

target_sources(gpipm_perception_components PRIVATE src/components/table_segmenter.cpp src/components/object_describer.cpp)
target_link_libraries(gpipm_perception_components PRIVATE gpipm_perception_parameters)
gpipm_register_component(gpipm_perception_components
  "gpipm_perception::TableSegmenter"
  "gpipm_perception::ObjectDescriber")

# Pictures are written by gpipm_viz's one PNG writer.
find_package(gpipm_viz REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
add_executable(gpipm-segment src/cli/segment_main.cpp)
find_package(CLI11 CONFIG REQUIRED)
target_link_libraries(gpipm-segment PRIVATE gpipm_perception_parameters gpipm_viz::gpipm_viz nlohmann_json::nlohmann_json
  CLI11::CLI11)
install(TARGETS gpipm-segment DESTINATION lib/gpipm_perception)

# `gpipm learn dataset` (lib/gpipm_perception/gpipm-learn-dataset, run by the gpipm dispatcher as a subcommand of
# gpipm_learning's `gpipm learn`, which stays free of PCL): descriptor CSVs from PCD files and MCAP recordings.
find_package(gpipm_bag REQUIRED)
add_executable(gpipm-learn-dataset src/cli/learn_dataset_main.cpp
  src/cli/learn_dataset/capture_source.cpp
  src/cli/learn_dataset/dataset_options.cpp
  src/cli/learn_dataset/interactive_labels.cpp
  src/cli/learn_dataset/label_file.cpp
  src/cli/learn_dataset/object_labels.cpp)
target_link_libraries(gpipm-learn-dataset PRIVATE gpipm_perception_parameters gpipm_bag::gpipm_bag gpipm_viz::gpipm_viz
  CLI11::CLI11)
install(TARGETS gpipm-learn-dataset DESTINATION lib/gpipm_perception)
if(BUILD_TESTING)
  get_filename_component(GPIPM_PERCEPTION_DEFAULT_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/data" ABSOLUTE)
  gpipm_add_command_test(test_learn_dataset gpipm-learn-dataset GPIPM_LEARN_DATASET_EXE
    LIBS gpipm_perception_parameters gpipm_bag::gpipm_bag TIMEOUT 300)
  target_compile_definitions(test_learn_dataset PRIVATE GPIPM_PERCEPTION_DEFAULT_DATA="${GPIPM_PERCEPTION_DEFAULT_DATA}")
  gpipm_add_command_test(test_segment_command gpipm-segment GPIPM_SEGMENT_EXE
    LIBS gpipm_perception nlohmann_json::nlohmann_json)
endif()
