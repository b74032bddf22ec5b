# Fast DDS 2.9 backend. fastddsgen (Java) generates the C++ types at build time.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
set_property(GLOBAL PROPERTY UPWASH_DDS_VENDOR_VERSION ${fastrtps_VERSION})  # for --version
find_program(UPWASH_FASTDDSGEN fastddsgen REQUIRED)

set(_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(_gen_sources "")
foreach(_idl ${UPWASH_IDL_FILES})
  get_filename_component(_name ${_idl} NAME_WE)
  set(_outputs ${_gen_dir}/${_name}.h ${_gen_dir}/${_name}.cxx
               ${_gen_dir}/${_name}PubSubTypes.h ${_gen_dir}/${_name}PubSubTypes.cxx)
  add_custom_command(
    OUTPUT ${_outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen_dir}
    COMMAND ${UPWASH_FASTDDSGEN} -replace -d ${_gen_dir} ${_idl}
    DEPENDS ${_idl}
    COMMENT "fastddsgen ${_name}.idl"
    VERBATIM)
  list(APPEND _gen_sources ${_outputs})
endforeach()

# The generated code, compiled without the project's warning flags (it is not
# ours to fix) and seen by our code as a SYSTEM include.
add_library(upwash_dds_wire_fastdds STATIC ${_gen_sources})
target_include_directories(upwash_dds_wire_fastdds SYSTEM PUBLIC ${_gen_dir})
target_link_libraries(upwash_dds_wire_fastdds PUBLIC fastcdr fastrtps)
set_target_properties(upwash_dds_wire_fastdds PROPERTIES POSITION_INDEPENDENT_CODE ON)

target_sources(upwash_dds PRIVATE
  endpoints.cpp
  glue.cpp
  participant.cpp
  qos.cpp
  waitset.cpp)
target_include_directories(upwash_dds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(upwash_dds PRIVATE upwash_dds_wire_fastdds)
