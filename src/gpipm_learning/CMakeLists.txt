cmake_minimum_required(VERSION 3.16)
project(gpipm_learning LANGUAGES CXX)

find_package(gpipm_cmake REQUIRED)  # gpipm_package(), gpipm_public_dependency(), gpipm_install_config()
gpipm_package()

gpipm_public_dependency(Eigen3 3.3 NO_MODULE)
find_package(ZLIB REQUIRED)
# The n x n factorisations and products of the GP go straight to BLAS/LAPACK (src/dense_linear_algebra.cpp)
# rather than through Eigen: no -march flags or EIGEN_USE_* macros, so every gpipm target sees the same
# Eigen configuration. Debian's OpenBLAS (libopenblas-dev) picks its kernels for the CPU at run time and
# contains LAPACK.
set(BLA_VENDOR OpenBLAS)
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)
find_package(Threads REQUIRED)

add_library(gpipm_learning SHARED
  src/class_parallel.cpp
  src/class_probabilities.cpp
  src/classifier.cpp
  src/classifier_update.cpp
  src/csv_dataset.cpp
  src/dataset.cpp
  src/dense_linear_algebra.cpp
  src/gp_classifier.cpp
  src/hyperparameter_search.cpp
  src/laplace_mode.cpp
  src/laplace_mode_search.cpp
  src/latent_prediction.cpp
  src/lbfgs.cpp
  src/marginal_likelihood.cpp
  src/model_file.cpp
  src/model_reader.cpp
  src/rbf_kernel.cpp
  src/standardizer.cpp
  src/stratified_folds.cpp
)
target_include_directories(gpipm_learning PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(gpipm_learning PUBLIC Eigen3::Eigen PRIVATE ZLIB::ZLIB LAPACK::LAPACK BLAS::BLAS Threads::Threads)

# Evaluation and the SVM baseline (libsvm, no CMake package of its own: Debian libsvm-dev).
find_path(LIBSVM_INCLUDE_DIR libsvm/svm.h)
find_library(LIBSVM_LIBRARY svm)
if(NOT LIBSVM_INCLUDE_DIR OR NOT LIBSVM_LIBRARY)
  message(FATAL_ERROR "libsvm not found (libsvm/svm.h, libsvm.so): install Debian's libsvm-dev")
endif()
target_sources(gpipm_learning PRIVATE
  src/classification_metrics.cpp
  src/classifier_file.cpp
  src/cross_validation.cpp
  src/domain_evaluation.cpp
  src/domain_evaluation_report.cpp
  src/evaluation_report.cpp
  src/grouped_folds.cpp
  src/gp_classifier_model.cpp
  src/libsvm_handles.cpp
  src/open_set.cpp
  src/open_set_classifier.cpp
  src/svm_classifier.cpp
  src/svm_model_file.cpp
)
target_include_directories(gpipm_learning PRIVATE ${LIBSVM_INCLUDE_DIR})
target_link_libraries(gpipm_learning PRIVATE ${LIBSVM_LIBRARY})

# PNG plots in their own library, so the classifier library needs no OpenCV.
gpipm_public_dependency(OpenCV COMPONENTS core imgproc imgcodecs)
add_library(gpipm_learning_plots SHARED src/plots.cpp)
# Pictures are written by gpipm_viz's one PNG writer.
find_package(gpipm_viz REQUIRED)
target_link_libraries(gpipm_learning_plots PUBLIC gpipm_learning opencv_core PRIVATE opencv_imgproc gpipm_viz::gpipm_viz)

# The cross-validated comparison with scikit-learn (bench/learning/compare.py, run with /usr/bin/python3).
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(fmt REQUIRED)
target_link_libraries(gpipm_learning_plots PRIVATE fmt::fmt)
get_filename_component(GPIPM_LEARNING_COMPARE_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/../../bench/learning/compare.py" ABSOLUTE)
get_filename_component(GPIPM_LEARNING_DATA_DEFAULT "${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/data" ABSOLUTE)
add_executable(learning_compare tools/learning_compare.cpp)
target_link_libraries(learning_compare PRIVATE gpipm_learning gpipm_learning_plots nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(learning_compare PRIVATE
  GPIPM_LEARNING_COMPARE_SCRIPT="${GPIPM_LEARNING_COMPARE_SCRIPT}"
  GPIPM_LEARNING_DATA_DEFAULT="${GPIPM_LEARNING_DATA_DEFAULT}")
install(TARGETS gpipm_learning_plots EXPORT gpipm_learningTargets LIBRARY DESTINATION lib)
install(TARGETS learning_compare RUNTIME DESTINATION lib/${PROJECT_NAME})

install(TARGETS gpipm_learning EXPORT gpipm_learningTargets LIBRARY DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
gpipm_install_config()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Default data folder: ../shared/data next to the workspace root; GPIPM_DATA overrides it at run time.
  get_filename_component(GPIPM_LEARNING_DEFAULT_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/data" ABSOLUTE)
  set(GPIPM_LEARNING_TESTS
    test_dataset
    test_laplace
    test_gradient
    test_prediction
    test_open_set
    test_model_file
    test_bad_input
    test_optimisation
    test_sklearn_binary
    test_mode_search
    test_laplace_mode_search
    test_classifier_update
  )
  # The tests' shared helpers, compiled once (in each of the 20 tests they were a fifth of the package's build).
  add_library(gpipm_learning_test_support STATIC test/test_support.cpp)
  target_link_libraries(gpipm_learning_test_support PUBLIC gpipm_learning GTest::gtest)
  target_compile_definitions(gpipm_learning_test_support PRIVATE
    GPIPM_LEARNING_DEFAULT_DATA="${GPIPM_LEARNING_DEFAULT_DATA}")
  foreach(name IN LISTS GPIPM_LEARNING_TESTS)
    add_executable(${name} test/${name}.cpp)
    target_link_libraries(${name} PRIVATE gpipm_learning_test_support)
    target_link_libraries(${name} PRIVATE gpipm_learning GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
      GPIPM_LEARNING_DEFAULT_DATA="${GPIPM_LEARNING_DEFAULT_DATA}"
      GPIPM_LEARNING_SCRIPTS="${CMAKE_CURRENT_SOURCE_DIR}/scripts")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endforeach()
  # Evaluation tests; test_plots also needs the plotting library.
  foreach(name IN ITEMS test_metrics test_cross_validation test_domain_evaluation test_svm test_svm_model_file
                        test_evaluation_bad_input test_plots)
    add_executable(${name} test/${name}.cpp)
    target_link_libraries(${name} PRIVATE gpipm_learning_test_support gpipm_learning gpipm_learning_plots opencv_imgcodecs gpipm_viz::gpipm_viz
      GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE GPIPM_LEARNING_DEFAULT_DATA="${GPIPM_LEARNING_DEFAULT_DATA}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endforeach()
endif()

# The `gpipm learn` command and the ObjectClassifier component (they link the DDS runtime; the library does not).
include(cmake/cli_and_components.cmake)
