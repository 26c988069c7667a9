# ics::planner: grasp selection, capture, translation, rotation and full plans (floating point).
add_library(ics_planner src/types.cpp src/grasp.cpp src/moves.cpp src/manipulation.cpp)
add_library(ics::planner ALIAS ics_planner)
target_include_directories(ics_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ics_planner PUBLIC ics::kernel ics::io)
