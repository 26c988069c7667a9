# ics::certify: certification with CGAL (Interval_nt filter, CORE::Expr, exact and interval kernels), GMP,
# MPFR and MPFI; one stage per file in src/.
find_package(CGAL REQUIRED)
find_library(MPFI_LIBRARY mpfi REQUIRED)
add_library(ics_certify
  src/exact_algebra.cpp src/cage_frame.cpp src/family_exact.cpp src/family_interval.cpp src/family_mpfi.cpp
  src/interval_filter.cpp src/exact_step.cpp src/cross_check.cpp src/mpfi_interval.cpp
  src/approach_check.cpp src/plan_walk.cpp src/exact_max_ics.cpp src/explain.cpp src/batch.cpp
  src/complete_certificate.cpp src/complete_walk.cpp src/squeeze_event.cpp
  src/squeeze_check.cpp)
add_library(ics::certify ALIAS ics_certify)
target_include_directories(ics_certify PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:include>)
set_target_properties(ics_certify PROPERTIES EXPORT_NAME certify)
find_package(Threads REQUIRED)
target_link_libraries(ics_certify PUBLIC ics::io PRIVATE CGAL::CGAL ${MPFI_LIBRARY} Threads::Threads)
