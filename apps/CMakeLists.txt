# The `ics` tool: a thin layer over the libraries.
# OMPL's CMake file names Boost libraries that libompl-dev does not pull in; libompl itself is
# all the peer needs.
find_library(OMPL_LIBRARY ompl REQUIRED)
find_path(OMPL_INCLUDE_DIR ompl/base/SpaceInformation.h PATH_SUFFIXES ompl-1.5 ompl-1.6 REQUIRED)
add_executable(ics main.cpp kernel_commands.cpp planner_commands.cpp certify_commands.cpp bench_command.cpp
               ompl_peer.cpp view_command.cpp complete_commands.cpp)
target_include_directories(ics PRIVATE ${OMPL_INCLUDE_DIR})
target_link_libraries(ics PRIVATE ics::kernel ics::io ics::planner ics::certify ics::pipeline ics::view ics::figures ics::bench nlohmann_json::nlohmann_json CLI11::CLI11
                      ${OMPL_LIBRARY})
set_target_properties(ics PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(ics PRIVATE ICS_VERSION="${PROJECT_VERSION}")
