# common/dds: the vendor-neutral DDS layer (include/, src/) and one backend
# folder per vendor. UPWASH_DDS_VENDOR picks the backend at configure time; the
# library target is upwash_dds (alias upwash::dds) either way.
set_property(CACHE UPWASH_DDS_VENDOR PROPERTY STRINGS ${UPWASH_DDS_VENDORS})
if(NOT UPWASH_DDS_VENDOR IN_LIST UPWASH_DDS_VENDORS)
  list(JOIN UPWASH_DDS_VENDORS ", " _valid_vendors)
  message(FATAL_ERROR "UPWASH_DDS_VENDOR is '${UPWASH_DDS_VENDOR}', which is not a DDS vendor "
                      "upwash supports. Valid values: ${_valid_vendors}.")
endif()
message(STATUS "upwash: DDS vendor ${UPWASH_DDS_VENDOR}")

# The wire types; each backend generates its code from these into its build dir.
get_filename_component(UPWASH_IDL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../idl ABSOLUTE)
set(UPWASH_IDL_FILES ${UPWASH_IDL_DIR}/upwash.idl)

add_library(upwash_dds
  src/common.cpp
  src/qos.cpp)
add_library(upwash::dds ALIAS upwash_dds)
target_include_directories(upwash_dds
  PUBLIC  ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(upwash_dds PUBLIC cxx_std_20)
target_link_libraries(upwash_dds PUBLIC Threads::Threads)
upwash_target_defaults(upwash_dds)

# The backend adds its sources (and the generated-type library) to upwash_dds.
add_subdirectory(${UPWASH_DDS_VENDOR})
