# A project of its own that uses an installed ics through find_package (run by tests/cli/consumer.sh).
cmake_minimum_required(VERSION 3.16)
project(ics_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ics 0.2 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ics::kernel ics::io ics::planner ics::certify)
