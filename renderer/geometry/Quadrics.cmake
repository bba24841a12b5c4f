set(RIBFARM_QUADRIC_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/Quadric.cpp
  ${CMAKE_CURRENT_LIST_DIR}/QuadricKinds.cpp
  ${CMAKE_CURRENT_LIST_DIR}/QuadricRoots.cpp
  ${CMAKE_CURRENT_LIST_DIR}/QuadricSurface.cpp
  ${CMAKE_CURRENT_LIST_DIR}/QuadricVariables.cpp)
