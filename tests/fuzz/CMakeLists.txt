# The scenario-loader fuzz target (preset `fuzz`: clang-14, libFuzzer + ASan + UBSan). Only the
# scenario library is built with it. ctest runs the regression inputs once each (fuzz_regressions);
# .ci/run fuzzes for a bounded time, seeded with the shipped scenarios.
add_executable(fuzz_scenario fuzz_scenario.cpp)
target_link_libraries(fuzz_scenario PRIVATE spinflate_scenario)
target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
enable_testing()
file(GLOB regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*)
add_test(NAME fuzz_regressions COMMAND fuzz_scenario ${regressions})
