# One Catch2 main for all test executables.
add_library(swarmsim_catch_main OBJECT catch_main.cpp)
target_link_libraries(swarmsim_catch_main PUBLIC Catch2::Catch2)
target_compile_options(swarmsim_catch_main PRIVATE -g0)

# swarmsim_add_test(NAME SOURCES... LIBS ... [LABELS ...]): one executable, registered with CTest.
function(swarmsim_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE swarmsim_catch_main Catch2::Catch2 ${T_LIBS})
  target_compile_options(${name} PRIVATE -g0)  # no debug info in test code: about a quarter less compile time
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # shared test helpers
  target_compile_definitions(${name} PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SWARMSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

# One folder per component (core/, netem/ .. orchestrator/), then the suites that run the executables (dds, faults,
# security, scripts).
foreach(component core netem scenario agent plant bus node orchestrator dds faults security scripts)
  add_subdirectory(${component})
endforeach()
