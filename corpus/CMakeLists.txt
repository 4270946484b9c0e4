# Corpora of objects (manifests, corpus scenes, runs and summaries) and the Slurm adapter.
file(GLOB CORPUS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(corpus ${CORPUS_SOURCES})
target_link_libraries(corpus PUBLIC report experiment PRIVATE nlohmann_json::nlohmann_json TBB::tbb Threads::Threads)
graspsim_install_library(corpus)
