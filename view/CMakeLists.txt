# ics::view: the self-contained HTML plan viewer (no CGAL: it takes a certify report as data).
add_library(ics_view src/viewer.cpp)
add_library(ics::view ALIAS ics_view)
target_include_directories(ics_view PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:include>)
set_target_properties(ics_view PROPERTIES EXPORT_NAME view)
target_link_libraries(ics_view PUBLIC ics::io ics::certify PRIVATE ics::kernel nlohmann_json::nlohmann_json)
