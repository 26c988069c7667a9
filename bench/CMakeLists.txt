# ics::bench: the instance families of `ics bench` and the verdicts it compares (no CGAL here:
# the exact verdicts go through ics::certify).
add_library(ics_bench src/families.cpp)
add_library(ics::bench ALIAS ics_bench)
target_include_directories(ics_bench PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ics_bench PUBLIC ics::kernel ics::io PRIVATE ics::certify)
