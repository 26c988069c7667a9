# ics::certify: exact certification with CGAL (CORE::Expr, exact kernel), GMP, MPFR and MPFI.
find_package(CGAL REQUIRED)
find_library(MPFI_LIBRARY mpfi REQUIRED)
add_library(ics_certify src/exact.cpp src/certify.cpp)
add_library(ics::certify ALIAS ics_certify)
target_include_directories(ics_certify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ics_certify PUBLIC ics::io PRIVATE CGAL::CGAL ${MPFI_LIBRARY})
