# ics::planner: grasp selection, capture, rigid-motion and paper cycles, full plans (floating point),
# and the planning frame (exact conversions of the written numbers with GMP and MPFR).
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
add_library(ics_planner src/types.cpp src/frame.cpp src/grasp.cpp src/approach.cpp src/moves.cpp src/rigid_cycle.cpp
            src/complete_moves.cpp src/manipulation.cpp src/plan_check.cpp src/scene_cage.cpp)
add_library(ics::planner ALIAS ics_planner)
target_include_directories(ics_planner PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:include>)
set_target_properties(ics_planner PROPERTIES EXPORT_NAME planner)
find_package(Threads REQUIRED)
target_link_libraries(ics_planner PUBLIC ics::kernel ics::io PRIVATE ${GMPXX_LIBRARY} ${MPFR_LIBRARY} ${GMP_LIBRARY}
                      Threads::Threads)
