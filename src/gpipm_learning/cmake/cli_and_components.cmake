# The command (`gpipm learn`, installed as lib/gpipm_learning/gpipm-learn) and the ObjectClassifier component.
# Kept apart from the library's CMakeLists: the library has no DDS; only the component links the runtime.
find_package(gpipm_runtime REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_executable(gpipm-learn src/cli/learn_main.cpp)
target_link_libraries(gpipm-learn PRIVATE gpipm_learning gpipm_learning_plots CLI11::CLI11)
# Only the runtime's header-only command-line rules (gpipm/command_line.hpp, command_options.hpp), not its DDS
# libraries; learning_compare (CMakeLists.txt) reads its options with them too.
foreach(tool gpipm-learn learning_compare)
  target_include_directories(${tool} PRIVATE $<TARGET_PROPERTY:gpipm_runtime::gpipm_runtime,INTERFACE_INCLUDE_DIRECTORIES>)
endforeach()
target_link_libraries(learning_compare PRIVATE CLI11::CLI11)
install(TARGETS gpipm-learn DESTINATION lib/gpipm_learning)

add_library(gpipm_learning_components SHARED src/components/object_classifier.cpp
  src/components/operator_corrections.cpp)
target_link_libraries(gpipm_learning_components PRIVATE gpipm_learning gpipm_runtime::gpipm_runtime)
gpipm_register_component(gpipm_learning_components "gpipm_learning::ObjectClassifier")
install(TARGETS gpipm_learning_components LIBRARY DESTINATION lib)

# The component over DDS (each test binary in its own DDS domain, see gpipm_add_gtest).
if(BUILD_TESTING)
  set(GPIPM_TEST_DOMAIN_BASE 210)
  # test_classifier_learning: learning from the operator's labels over DDS (`labelled`), the updated model saved
  # beside the original.
  foreach(name IN ITEMS test_object_classifier test_classifier_learning)
    gpipm_add_gtest(${name} test/${name}.cpp
      LIBS gpipm_learning_test_support gpipm_learning gpipm_runtime::gpipm_runtime TIMEOUT 120)
    target_compile_definitions(${name} PRIVATE
      GPIPM_LEARNING_DEFAULT_DATA="${GPIPM_LEARNING_DEFAULT_DATA}"
      GPIPM_LEARNING_COMPONENTS_LIBRARY="$<TARGET_FILE:gpipm_learning_components>")
    add_dependencies(${name} gpipm_learning_components)
  endforeach()
  # `gpipm learn` as a process: unlabelled data, messages naming both files, output folders made before the work.
  gpipm_add_command_test(test_learn_command gpipm-learn GPIPM_LEARN_EXE)
endif()
