# tests/unit/dds: the DDS layer against the vendor chosen by UPWASH_DDS_VENDOR.
#
# Every test process here runs through tests/netns-run, i.e. inside a private
# network namespace whose only interface is lo, so no DDS packet leaves the
# machine (default discovery multicasts on every interface). That is why the
# tests are registered one ctest entry per gtest suite with add_test(...
# COMMAND netns-run ...) rather than with gtest_discover_tests. They carry the
# ctest label "dds"; each suite uses its own DDS domain ids.
get_filename_component(_upwash_root ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)
set(UPWASH_NETNS_RUN ${_upwash_root}/tests/netns-run)
set(_deploy_dds ${_upwash_root}/deploy/dds)
# The user-profile variable and the shipped loopback-only profile of the vendor.
if(UPWASH_DDS_VENDOR STREQUAL "fastdds")
  set(_profile_variable FASTRTPS_DEFAULT_PROFILES_FILE)
  set(_profile_value ${_deploy_dds}/fastdds-loopback.xml)
else()
  set(_profile_variable CYCLONEDDS_URI)
  set(_profile_value file://${_deploy_dds}/cyclonedds-loopback.xml)
endif()

# The other process of the multi-process tests.
add_executable(upwash_dds_peer dds_peer.cpp)
target_link_libraries(upwash_dds_peer PRIVATE upwash::dds)
upwash_target_defaults(upwash_dds_peer)

add_executable(upwash_dds_tests
  test_durability.cpp
  test_formation.cpp
  test_instances.cpp
  test_participant.cpp
  test_partition.cpp
  test_profile.cpp
  test_qos.cpp
  test_reader.cpp
  test_roundtrip.cpp
  test_schema.cpp
  test_serialized.cpp
  test_status.cpp
  test_waitset.cpp)
target_link_libraries(upwash_dds_tests PRIVATE upwash::dds GTest::gtest_main)
# test_schema.cpp calls the backend's converters through src/through_wire.hpp.
target_include_directories(upwash_dds_tests PRIVATE ${_upwash_root}/common/dds/src)
target_compile_definitions(upwash_dds_tests PRIVATE
  UPWASH_DDS_PEER="$<TARGET_FILE:upwash_dds_peer>"
  UPWASH_DEPLOY_DDS_DIR="${_deploy_dds}"
  UPWASH_TEST_EXPECTED_VENDOR="${UPWASH_DDS_VENDOR}")
add_dependencies(upwash_dds_tests upwash_dds_peer)
upwash_target_defaults(upwash_dds_tests)

# upwash_add_dds_test(NAME FILTER [NO_MULTICAST] [PROFILE] [DOMAIN_OFFSET n] [TIMEOUT s])
#   one ctest entry: the gtest FILTER inside a private network namespace.
#   PROFILE runs it with deploy/dds/<vendor>-loopback.xml as the user's profile.
function(upwash_add_dds_test name filter)
  cmake_parse_arguments(T "NO_MULTICAST;PROFILE" "DOMAIN_OFFSET;TIMEOUT" "" ${ARGN})
  set(netns_args "")
  if(T_NO_MULTICAST)
    set(netns_args --no-multicast)
  endif()
  add_test(NAME ${name}
           COMMAND ${UPWASH_NETNS_RUN} ${netns_args} $<TARGET_FILE:upwash_dds_tests> --gtest_filter=${filter})
  set(env "UPWASH_DDS_TEST_DOMAIN_OFFSET=${T_DOMAIN_OFFSET}")
  if(T_PROFILE)
    list(APPEND env "${_profile_variable}=${_profile_value}")
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 60)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "dds" TIMEOUT ${T_TIMEOUT} ENVIRONMENT "${env}")
endfunction()

# Default vendor configuration, multicast discovery on lo inside the namespace.
upwash_add_dds_test(dds.qos        "Qos.*")
upwash_add_dds_test(dds.roundtrip  "RoundTrip.*")
upwash_add_dds_test(dds.schema     "Schema.*")
upwash_add_dds_test(dds.serialized "Serialized.*")
upwash_add_dds_test(dds.instances  "Instances.*")
upwash_add_dds_test(dds.durability "Durability.*")
upwash_add_dds_test(dds.status     "Status.*")
upwash_add_dds_test(dds.partition  "Partition.*")
upwash_add_dds_test(dds.participant "Participant.*")
upwash_add_dds_test(dds.reader     "Reader.*")
upwash_add_dds_test(dds.waitset    "WaitSet.*:DataCallback.*")
upwash_add_dds_test(dds.formation  "Formation.*")
upwash_add_dds_test(dds.profile    "Profile.*")
# The same multi-process tests with the shipped loopback-only profile and no
# multicast at all in the namespace (other domain ids: offset 50).
upwash_add_dds_test(dds.loopback_profile.roundtrip "RoundTrip.EveryTypeThroughAnotherProcessAndBack"
                    PROFILE NO_MULTICAST DOMAIN_OFFSET 50)
upwash_add_dds_test(dds.loopback_profile.status "Status.AKilledWriterProcessIsNoticedByLivelinessAndDeadline"
                    PROFILE NO_MULTICAST DOMAIN_OFFSET 50)
upwash_add_dds_test(dds.loopback_profile.formation "Formation.*"
                    PROFILE NO_MULTICAST DOMAIN_OFFSET 50)
# With the profile nothing goes to another interface (a veth inside the
# namespace stands in for eth0); the vendor defaults, as a control, do send there.
add_test(NAME dds.loopback_profile.stays_on_lo
         COMMAND ${UPWASH_NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/stays_on_loopback.sh
                 $<TARGET_FILE:upwash_dds_tests> ${_profile_variable} ${_profile_value})
set_tests_properties(dds.loopback_profile.stays_on_lo PROPERTIES LABELS "dds" TIMEOUT 60)
# The idlc plugin (common/dds/idlgen) refuses, with FILE:LINE, what it cannot map.
add_test(NAME dds.idlgen.refusals
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/idlgen/test_refusals.sh ${UPWASH_IDLC} $<TARGET_FILE:upwash_idlgen>
                 ${CMAKE_CURRENT_SOURCE_DIR}/idlgen)
set_tests_properties(dds.idlgen.refusals PROPERTIES LABELS "dds" TIMEOUT 60)
