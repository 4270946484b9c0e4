# Each tools/<name>.cpp with a main() is one CLI; tools/lib/*.cc is the pipeline library they share.
file(GLOB TOOLS_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lib/*.cc)
if(TOOLS_LIB_SOURCES)
  add_library(tools_lib ${TOOLS_LIB_SOURCES})
  target_link_libraries(tools_lib PUBLIC core quasistatic dynamics render
    TBB::tbb nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads)
else()
  add_library(tools_lib INTERFACE)
  target_link_libraries(tools_lib INTERFACE core quasistatic dynamics render
    TBB::tbb nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads)
endif()

foreach(tool simulate make_objects)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}.cpp)
    add_executable(${tool} ${tool}.cpp)
    target_link_libraries(${tool} PRIVATE tools_lib)
  endif()
endforeach()
