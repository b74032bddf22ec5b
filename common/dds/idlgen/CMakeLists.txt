# The upwash generator plugin for Cyclone's IDL compiler (idlc -l PATH): from
# idl/upwash.idl it writes the project's message structs, finite() checks,
# field visitor and both vendors' converters into the build tree. Built and run
# in either vendor's build (idlc is the parser; its C output is not used here).
find_program(UPWASH_IDLC idlc REQUIRED)
find_library(UPWASH_CYCLONEDDS_IDL_LIB cycloneddsidl REQUIRED)
find_path(UPWASH_IDLC_INCLUDE_DIR idlc/generator.h REQUIRED)

# libcycloneddsidlupwash.so, the name idlc's `-l upwash` would look for.
add_library(upwash_idlgen MODULE builder.cpp emit.cpp plugin.c)
set_target_properties(upwash_idlgen PROPERTIES OUTPUT_NAME cycloneddsidlupwash PREFIX lib
                                               CXX_VISIBILITY_PRESET hidden)
target_include_directories(upwash_idlgen SYSTEM PRIVATE ${UPWASH_IDLC_INCLUDE_DIR})
target_link_libraries(upwash_idlgen PRIVATE ${UPWASH_CYCLONEDDS_IDL_LIB})
target_compile_features(upwash_idlgen PRIVATE c_std_11)
upwash_target_defaults(upwash_idlgen)
