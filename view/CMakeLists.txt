# ics::view: the self-contained HTML plan viewer (no CGAL: it takes a certify report as data).
add_library(ics_view src/viewer.cpp)
add_library(ics::view ALIAS ics_view)
target_include_directories(ics_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ics_view PUBLIC ics::io ics::certify PRIVATE ics::kernel nlohmann_json::nlohmann_json)
