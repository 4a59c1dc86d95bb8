# libFuzzer harnesses (preset fuzz: clang, ASan + UBSan, coverage instrumentation everywhere).
# scripts/fuzz.sh builds them and runs each on its seed corpus (tests/fuzz/corpus/<name>) for a bounded time.
foreach(name frame_decoder scenario campaign)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE rocket_warnings)
endforeach()
target_link_libraries(fuzz_frame_decoder PRIVATE rocket_firmware)
target_link_libraries(fuzz_scenario PRIVATE rocket_sim)
target_link_libraries(fuzz_campaign PRIVATE rocket_campaign)
