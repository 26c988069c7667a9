# ics::pipeline: planning as a user runs it, scene -> planner -> plan file -> certify -> verdict:
# the plan written, read back and certified exactly as written; the complete criterion's fallback.
add_library(ics_pipeline src/certified_plan.cpp)
add_library(ics::pipeline ALIAS ics_pipeline)
target_include_directories(ics_pipeline PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:include>)
set_target_properties(ics_pipeline PROPERTIES EXPORT_NAME pipeline)
target_link_libraries(ics_pipeline PUBLIC ics::planner ics::certify ics::io)
