# The bus: typed pub/sub over Fast DDS, Cyclone DDS or memory. The only code that includes a vendor header.
add_library(swarmsim_bus
  src/bus.cpp
  src/discovery.cpp
  src/topics.cpp
  src/memory/memory_participant.cpp)
target_include_directories(swarmsim_bus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_bus PRIVATE Threads::Threads)

if(SWARMSIM_WITH_FASTDDS)
  target_sources(swarmsim_bus PRIVATE src/fast/fast_participant.cpp)
  target_link_libraries(swarmsim_bus PRIVATE swarmsim_idl_fast)
  target_compile_definitions(swarmsim_bus PRIVATE SWARMSIM_BUS_HAVE_FASTDDS)
endif()
if(SWARMSIM_WITH_CYCLONEDDS)
  target_sources(swarmsim_bus PRIVATE src/cyclone/cyclone_participant.cpp)
  target_link_libraries(swarmsim_bus PRIVATE swarmsim_idl_cyclone)
  target_compile_definitions(swarmsim_bus PRIVATE SWARMSIM_BUS_HAVE_CYCLONEDDS)
endif()

# swarmsim-bus-peer: the echo process of the multi-process bus tests and the one-way latency bench.
add_executable(swarmsim_bus_peer bench/bus_peer.cpp)
set_target_properties(swarmsim_bus_peer PROPERTIES OUTPUT_NAME swarmsim-bus-peer)
target_link_libraries(swarmsim_bus_peer PRIVATE swarmsim_bus CLI11::CLI11 Threads::Threads)
