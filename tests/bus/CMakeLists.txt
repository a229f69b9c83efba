# Bus tests (label bus). Each DDS test case uses its own domain id (140..185) and partition "<test>_<pid>".

# swarmsim_skip_executable / swarmsim_skip_test (tests/CMakeLists.txt): a vendor not built reports SKIPPED (exit 77).
swarmsim_add_test(test_bus_config SOURCES test_bus_config.cpp LIBS swarmsim_bus LABELS bus)
foreach(backend memory fast cyclone mixed processes)
  swarmsim_skip_executable(test_bus_${backend} SOURCES test_bus_${backend}.cpp LIBS Threads::Threads)
endforeach()
# The [timing] cases (the deadline's 0.2 s, wait(timeout, n) against a 0.1 s late write) time wall-clock intervals:
# they run as test_bus_<backend>_timing, RUN_SERIAL (never next to another test under ctest -j); the rest in parallel.
foreach(backend memory fast cyclone mixed)
  swarmsim_skip_test(test_bus_${backend} test_bus_${backend} ARGS "~[timing]" LABELS bus TIMEOUT 60)
  swarmsim_skip_test(test_bus_${backend}_timing test_bus_${backend} ARGS "[timing]" LABELS "bus;timing" TIMEOUT 60)
  set_tests_properties(test_bus_${backend}_timing PROPERTIES RUN_SERIAL TRUE)
endforeach()
swarmsim_skip_test(test_bus_processes test_bus_processes LABELS bus TIMEOUT 60)
# The multi-process test spawns the echo peer built in bus/.
add_dependencies(test_bus_processes swarmsim_bus_peer)
target_compile_definitions(test_bus_processes PRIVATE SWARMSIM_BUS_PEER="$<TARGET_FILE:swarmsim_bus_peer>")
