# ics::io: JSON scene and plan files that keep every number's written text (for exact use).
add_library(ics_io src/json.cpp src/number.cpp src/scene_io.cpp src/plan_io.cpp)
add_library(ics::io ALIAS ics_io)
target_include_directories(ics_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:include>)
set_target_properties(ics_io PROPERTIES EXPORT_NAME io)
target_link_libraries(ics_io PUBLIC ics::kernel PRIVATE nlohmann_json::nlohmann_json)
