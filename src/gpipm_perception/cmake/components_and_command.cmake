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

add_executable(gpipm-segment src/cli/segment_main.cpp)
target_link_libraries(gpipm-segment PRIVATE gpipm_perception_parameters)
install(TARGETS gpipm-segment DESTINATION lib/gpipm_perception)
