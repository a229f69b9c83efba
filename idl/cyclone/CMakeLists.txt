# idlc (Cyclone DDS 0.10 C generator): swarm.c/.h with one dds_topic_descriptor_t per struct.
idlc_generate(TARGET swarmsim_idl_cyclone_gen FILES ${SWARMSIM_IDL_FILE} DEFAULT_EXTENSIBILITY final)
add_library(swarmsim_idl_cyclone STATIC)
target_link_libraries(swarmsim_idl_cyclone PRIVATE swarmsim_idl_cyclone_gen PUBLIC CycloneDDS::ddsc)
target_include_directories(swarmsim_idl_cyclone SYSTEM PUBLIC ${SWARMSIM_IDL_GEN_DIR})
target_compile_options(swarmsim_idl_cyclone PRIVATE -w)
set_target_properties(swarmsim_idl_cyclone PROPERTIES POSITION_INDEPENDENT_CODE ON)
