cmake_minimum_required(VERSION 3.16)
project(gpipm_benchmarks LANGUAGES CXX)

find_package(gpipm_cmake REQUIRED)  # gpipm_package(), gpipm_public_dependency(), gpipm_install_config()
gpipm_package()

find_package(gpipm_runtime REQUIRED)

# One executable, role chosen by the first argument (intra, pub, sub, ping, pong); run.sh drives it.
add_executable(transport_bench transport/transport_bench.cpp)
target_link_libraries(transport_bench PRIVATE gpipm_runtime::gpipm_runtime)
install(TARGETS transport_bench DESTINATION lib/${PROJECT_NAME})
install(PROGRAMS transport/run.sh DESTINATION lib/${PROJECT_NAME} RENAME transport_run.sh)

# The GP fit benchmark against scikit-learn (learning/fit_run.sh drives it).
find_package(gpipm_learning REQUIRED)
add_executable(learning_fit_bench learning/fit_bench.cpp)
target_link_libraries(learning_fit_bench PRIVATE gpipm_learning::gpipm_learning)
install(TARGETS learning_fit_bench DESTINATION lib/${PROJECT_NAME})
install(PROGRAMS learning/fit_run.sh DESTINATION lib/${PROJECT_NAME} RENAME learning_fit_run.sh)
install(PROGRAMS learning/digits256.py learning/fit_sklearn.py DESTINATION lib/${PROJECT_NAME})
# The operator's update of the GP (warm-started mode search, theta kept) against a fixed-theta refit.
add_executable(learning_update_bench learning/update_bench.cpp)
target_link_libraries(learning_update_bench PRIVATE gpipm_learning::gpipm_learning)
install(TARGETS learning_update_bench DESTINATION lib/${PROJECT_NAME})

# The MCAP writer's throughput against a plain write (gpipm_bag).
find_package(gpipm_bag REQUIRED)
add_executable(mcap_write_bench bag/mcap_write_bench.cpp)
target_link_libraries(mcap_write_bench PRIVATE gpipm_bag::gpipm_bag)
install(TARGETS mcap_write_bench DESTINATION lib/${PROJECT_NAME})
install(PROGRAMS bag/record_bench.sh DESTINATION lib/${PROJECT_NAME} RENAME bag_record_run.sh)
install(PROGRAMS bag/fuzz_run.sh DESTINATION lib/${PROJECT_NAME} RENAME bag_fuzz_run.sh)

# Segmentation in clutter against ground truth, beside PCL's LCCP and the thesis's chain (perception/clutter_run.sh).
find_package(gpipm_perception REQUIRED)
find_package(gpipm_viz REQUIRED)
add_executable(clutter_bench perception/clutter_bench.cpp)
target_link_libraries(clutter_bench PRIVATE gpipm_perception::gpipm_perception gpipm_perception::gpipm_perception_parameters
  gpipm_viz::gpipm_viz)
install(TARGETS clutter_bench DESTINATION lib/${PROJECT_NAME})
install(PROGRAMS perception/clutter_run.sh DESTINATION lib/${PROJECT_NAME} RENAME clutter_run.sh)

# The simulated RGB-D camera's render time (gpipm_sim).
find_package(gpipm_sim REQUIRED)
add_executable(render_bench sim/render_bench.cpp)
target_link_libraries(render_bench PRIVATE gpipm_sim::gpipm_sim)
install(TARGETS render_bench DESTINATION lib/${PROJECT_NAME})
# The simulator's categories against real mOSD segments and YCB meshes (issue 25): resting dimensions per category.
add_executable(category_review sim/category_review.cpp)
target_link_libraries(category_review PRIVATE gpipm_sim::gpipm_sim gpipm_perception::gpipm_perception
  gpipm_perception::gpipm_perception_parameters)
install(TARGETS category_review DESTINATION lib/${PROJECT_NAME})

# The sorting demo for a long time (bench/soak/run.sh drives it): memory, threads, descriptors, losses, cycle time.
find_package(gpipm_container REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_executable(soak_run soak/soak_run.cpp soak/process_usage.cpp soak/soak_summary.cpp soak/soak_plot.cpp)
target_link_libraries(soak_run PRIVATE gpipm_container::gpipm_container ${OpenCV_LIBS})
target_include_directories(soak_run PRIVATE ${OpenCV_INCLUDE_DIRS})
install(TARGETS soak_run DESTINATION lib/${PROJECT_NAME})
install(PROGRAMS soak/run.sh DESTINATION lib/${PROJECT_NAME} RENAME soak_run.sh)
