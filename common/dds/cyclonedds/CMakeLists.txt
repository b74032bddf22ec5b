# Cyclone DDS 0.10 backend (C API). idlc generates the C types at build time.
find_package(CycloneDDS REQUIRED)
set_property(GLOBAL PROPERTY UPWASH_DDS_VENDOR_VERSION ${CycloneDDS_VERSION})  # for --version

# idlc_generate makes an INTERFACE target whose sources would be compiled into
# every target linking it (with our warning flags); compile them once here,
# without them, and hand out the generated header as a SYSTEM include.
idlc_generate(TARGET upwash_dds_idl_cyclonedds FILES ${UPWASH_IDL_FILES}
              WARNINGS no-implicit-extensibility)
add_library(upwash_dds_wire_cyclonedds STATIC)
target_link_libraries(upwash_dds_wire_cyclonedds PRIVATE upwash_dds_idl_cyclonedds PUBLIC CycloneDDS::ddsc)
target_include_directories(upwash_dds_wire_cyclonedds SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
set_target_properties(upwash_dds_wire_cyclonedds PROPERTIES POSITION_INDEPENDENT_CODE ON)

target_sources(upwash_dds PRIVATE
  endpoints.cpp
  glue.cpp
  participant.cpp
  qos.cpp
  waitset.cpp)
target_include_directories(upwash_dds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(upwash_dds PRIVATE upwash_dds_wire_cyclonedds)
