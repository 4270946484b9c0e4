# The Python module `graspsim` (docs/design.md section 16): one target, every pybind11 type in
# module.cc. Built as build/python/graspsim.<abi>.so; installed into GRASPSIM_PYTHON_INSTALL_DIR.
pybind11_add_module(graspsim_python MODULE NO_EXTRAS module.cc scene_handle.cc)
set_target_properties(graspsim_python PROPERTIES OUTPUT_NAME graspsim)
target_link_libraries(graspsim_python PRIVATE report experiment TBB::tbb)
install(TARGETS graspsim_python LIBRARY DESTINATION ${GRASPSIM_PYTHON_INSTALL_DIR})
