# The grasp-planning experiment (RunScene), the fidelity report's model variants with their ground
# truths and firmness (ground_truth.cc), and the design sweep.
file(GLOB EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(experiment ${EXPERIMENT_SOURCES})
target_link_libraries(experiment PUBLIC core quasistatic dynamics PRIVATE TBB::tbb nlohmann_json::nlohmann_json Threads::Threads)
graspsim_install_library(experiment)
