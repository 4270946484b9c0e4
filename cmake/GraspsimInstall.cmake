# graspsim_install_library(TARGET [PRIVATE_HEADERS h...]): installs a library folder's static
# library into the export set graspsimTargets (imported as graspsim::TARGET) and its public
# headers into include/graspsim/<folder>/, so that `#include "core/scene.h"` works as in the tree.
# PRIVATE_HEADERS (file names in the folder) are the adapters' headers, which no public header
# includes (docs/design.md section 2); they stay out of the installed tree.
function(graspsim_install_library target)
  cmake_parse_arguments(ARG "" "" "PRIVATE_HEADERS" ${ARGN})
  file(RELATIVE_PATH folder ${GRASPSIM_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  foreach(h IN LISTS ARG_PRIVATE_HEADERS)
    list(REMOVE_ITEM headers ${CMAKE_CURRENT_SOURCE_DIR}/${h})
  endforeach()
  install(FILES ${headers} DESTINATION ${GRASPSIM_INCLUDE_INSTALL_DIR}/${folder})
  install(TARGETS ${target} EXPORT graspsimTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()
