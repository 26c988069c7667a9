# libFuzzer targets (clang only): configure with -DICS_BUILD_FUZZERS=ON and clang++.
set(ICS_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
foreach(target scene plan kernel certify)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_compile_options(fuzz_${target} PRIVATE ${ICS_FUZZ_FLAGS})
  target_link_options(fuzz_${target} PRIVATE ${ICS_FUZZ_FLAGS})
  target_link_libraries(fuzz_${target} PRIVATE ics::io ics::kernel)
endforeach()
target_link_libraries(fuzz_certify PRIVATE ics::certify)
