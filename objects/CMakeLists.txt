# The object generators: the shipped objects and the random corpus objects, over one Revolve.
file(GLOB OBJECTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(objects ${OBJECTS_SOURCES})
target_link_libraries(objects PUBLIC core)
graspsim_install_library(objects)
