# Bus tests (label bus). Each DDS test case uses its own domain id (140..185) and partition "<test>_<pid>".

# Tests that may report SKIPPED (a vendor not built, no root): skip_main.cpp exits 77 (SKIP_RETURN_CODE) when a
# case skipped and none failed (skip.hpp). Also used by tests/security (added after this folder).
add_library(swarmsim_catch_skip_main OBJECT skip_main.cpp)
target_link_libraries(swarmsim_catch_skip_main PUBLIC Catch2::Catch2)
target_compile_options(swarmsim_catch_skip_main PRIVATE -g0)
target_compile_definitions(swarmsim_catch_skip_main PRIVATE SWARMSIM_TEST_WITH_FASTDDS=$<BOOL:${SWARMSIM_WITH_FASTDDS}>
                                                            SWARMSIM_TEST_WITH_CYCLONEDDS=$<BOOL:${SWARMSIM_WITH_CYCLONEDDS}>)
target_include_directories(swarmsim_catch_skip_main PRIVATE ${PROJECT_SOURCE_DIR}/bus/include)

# swarmsim_skip_executable(NAME SOURCES... LIBS ...): a test executable with the skipping main (not registered).
function(swarmsim_skip_executable name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE swarmsim_catch_skip_main Catch2::Catch2 swarmsim_bus ${T_LIBS})
  target_compile_options(${name} PRIVATE -g0)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/bus)
  target_compile_definitions(${name} PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SWARMSIM_BINARY_DIR="${PROJECT_BINARY_DIR}"
                                             SWARMSIM_TEST_WITH_FASTDDS=$<BOOL:${SWARMSIM_WITH_FASTDDS}>
                                             SWARMSIM_TEST_WITH_CYCLONEDDS=$<BOOL:${SWARMSIM_WITH_CYCLONEDDS}>)
endfunction()

# swarmsim_skip_test(TEST EXE [ARGS ...] [LABELS ...] [TIMEOUT s]): registers EXE ARGS with SKIP_RETURN_CODE 77.
function(swarmsim_skip_test test exe)
  cmake_parse_arguments(T "" "TIMEOUT" "ARGS;LABELS" ${ARGN})
  add_test(NAME ${test} COMMAND ${exe} ${T_ARGS})
  set_tests_properties(${test} PROPERTIES SKIP_RETURN_CODE 77 LABELS "${T_LABELS}")
  if(T_TIMEOUT)
    set_tests_properties(${test} PROPERTIES TIMEOUT ${T_TIMEOUT})
  endif()
endfunction()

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
