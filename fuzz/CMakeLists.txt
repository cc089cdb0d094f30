# libFuzzer targets (configure with clang and -DHAZE_FUZZ=ON; `make fuzz`).
foreach(target scene vol mesh cli serialized)
  add_executable(${target}_fuzz ${target}_fuzz.cpp harness.cpp)
  target_link_libraries(${target}_fuzz PRIVATE hazelib)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()
