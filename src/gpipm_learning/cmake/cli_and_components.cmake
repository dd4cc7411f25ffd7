# The command (`gpipm learn`, installed as lib/gpipm_learning/gpipm-learn) and the ObjectClassifier component.
# Kept apart from the library's CMakeLists: the library has no DDS; only the component links the runtime.
find_package(gpipm_runtime REQUIRED)

add_executable(gpipm-learn src/cli/learn_main.cpp)
target_link_libraries(gpipm-learn PRIVATE gpipm_learning gpipm_learning_plots)
install(TARGETS gpipm-learn DESTINATION lib/gpipm_learning)

add_library(gpipm_learning_components SHARED src/components/object_classifier.cpp)
target_link_libraries(gpipm_learning_components PRIVATE gpipm_learning gpipm_runtime::gpipm_runtime)
gpipm_register_component(gpipm_learning_components "gpipm_learning::ObjectClassifier")
install(TARGETS gpipm_learning_components LIBRARY DESTINATION lib)
