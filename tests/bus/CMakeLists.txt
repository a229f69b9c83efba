# Bus tests (label bus). Each DDS test case uses its own domain id (140..185) and partition "<test>_<pid>".
swarmsim_add_test(test_bus_config SOURCES test_bus_config.cpp LIBS swarmsim_bus LABELS bus)
foreach(backend memory fast cyclone mixed processes)
  swarmsim_add_test(test_bus_${backend} SOURCES test_bus_${backend}.cpp LIBS swarmsim_bus Threads::Threads LABELS bus)
  set_tests_properties(test_bus_${backend} PROPERTIES TIMEOUT 60)
endforeach()
# The multi-process test spawns the echo peer built in bus/.
add_dependencies(test_bus_processes swarmsim_bus_peer)
target_compile_definitions(test_bus_processes PRIVATE SWARMSIM_BUS_PEER="$<TARGET_FILE:swarmsim_bus_peer>")
