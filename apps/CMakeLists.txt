# The `ics` command-line tool: a thin layer over the libraries.
add_executable(ics main.cpp kernel_commands.cpp planner_commands.cpp certify_commands.cpp svg.cpp pictures.cpp plan_pictures.cpp)
target_link_libraries(ics PRIVATE ics::kernel ics::io ics::planner ics::certify nlohmann_json::nlohmann_json CLI11::CLI11)
set_target_properties(ics PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
