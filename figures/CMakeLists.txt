# ics::figures: the SVG pictures (scenes, curves, plans, escape paths, capture regions), no CGAL.
add_library(ics_figures src/svg.cpp src/pictures.cpp src/plan_pictures.cpp src/complete_pictures.cpp src/bench_plots.cpp)
add_library(ics::figures ALIAS ics_figures)
target_include_directories(ics_figures PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:include>)
set_target_properties(ics_figures PROPERTIES EXPORT_NAME figures)
target_link_libraries(ics_figures PUBLIC ics::kernel ics::io ics::planner)
