# ics::kernel: floating-point cage geometry (Eigen only).
add_library(ics_kernel
  src/harmonic.cpp
  src/polynomial.cpp
  src/scene.cpp
  src/cage.cpp
  src/max_ics.cpp
  src/offset_fit.cpp
  src/complete.cpp
  src/complete_max_ics.cpp
  src/jam_walk.cpp
  src/escape.cpp
  src/escape_frame.cpp)
add_library(ics::kernel ALIAS ics_kernel)
target_include_directories(ics_kernel PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:include>)
set_target_properties(ics_kernel PROPERTIES EXPORT_NAME kernel)
target_link_libraries(ics_kernel PUBLIC Eigen3::Eigen)
