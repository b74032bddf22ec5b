# Tests that run the executables as a user would.
if(TARGET upwash-lab)
  add_test(NAME lab_cli_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lab_cli_test.sh $<TARGET_FILE:upwash-lab>
                                     ${PROJECT_SOURCE_DIR})
  set_tests_properties(lab_cli_test PROPERTIES TIMEOUT 900)
  # tests/corpus: bad scenarios and points files, each refused with the one line it names.
  add_test(NAME corpus COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus_test.sh $<TARGET_FILE:upwash-lab>
                               ${PROJECT_SOURCE_DIR})
  set_tests_properties(corpus PROPERTIES TIMEOUT 120)
endif()

# Multi-process runs: each case in its own private network namespace (tests/netns-run), on its
# own DDS domain, bounded in time.
if(UPWASH_BUILD_DDS)
  set(domain 150)
  foreach(case same-as-in-process reverse-and-late two-shards wall-clock invalid-data process-dies kill-each kill-two
               freeze stall two-runs fail-safe wall-clock-restart identity mixed-vendors)
    math(EXPR domain "${domain} + 1")
    add_test(NAME distributed_${case}
             COMMAND ${PROJECT_SOURCE_DIR}/tests/netns-run ${CMAKE_CURRENT_SOURCE_DIR}/distributed_run_test.sh
                     ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${case} ${domain})
    # fail-safe and wall-clock are wall-clock runs of 8-9 processes at 1 kHz: on Fast DDS 2.9 on the
    # 2-core project machine the wake shard gets the Poses and requests 10-25 ms late (2026-12-20,
    # 4 s runs: 100-200 of 4,000 ticks measured over UDP, 2,100-2,400 with SHM; Cyclone 4,000 of
    # 4,000; docs/PROTOCOL.md "Late data"), and the followers do not converge. Not a regression of
    # upwash: a build of 2026-12-18 (afa1501) misses as many on this machine. So they run on the
    # default vendor only (not `dds`) until Fast DDS keeps up here.
    set(labels "dds;integration")
    if(case STREQUAL "fail-safe" OR case STREQUAL "wall-clock")
      set(labels "integration")
    endif()
    set_tests_properties(distributed_${case} PROPERTIES LABELS "${labels}" TIMEOUT 400 RUN_SERIAL TRUE
                                                        SKIP_RETURN_CODE 77)
  endforeach()
  # The shipped formations; the 16-aircraft one is `slow` and not `dds`, so tests/run runs it for the
  # first (default) vendor only.
  foreach(formation v5 echelon8 two-formations v9 v16)
    math(EXPR domain "${domain} + 1")
    set(labels "dds;integration")
    if(formation STREQUAL "v16")
      set(labels "slow;integration")
    endif()
    add_test(NAME distributed_formation-${formation}
             COMMAND ${PROJECT_SOURCE_DIR}/tests/netns-run ${CMAKE_CURRENT_SOURCE_DIR}/distributed_run_test.sh
                     ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} formation-${formation} ${domain})
    set_tests_properties(distributed_formation-${formation} PROPERTIES LABELS "${labels}" TIMEOUT 600 RUN_SERIAL TRUE)
  endforeach()
  # One run across three test hosts (network namespaces), clean and with lossy links.
  # mixed: host c on the other vendor's build; run once, from the default vendor's build (not `dds`:
  # from the other build it would be the same pair of vendors again).
  # Not here: hosts_run_test.sh's `wall` case (1 kHz over lossy, delayed links), which does not
  # converge on the 2-core project machine yet (README, Reliability); run it by hand.
  foreach(case lockstep lossy mixed)
    math(EXPR domain "${domain} + 1")
    add_test(NAME hosts_${case}
             COMMAND ${PROJECT_SOURCE_DIR}/tests/netns-run ${CMAKE_CURRENT_SOURCE_DIR}/hosts_run_test.sh
                     ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${case} ${domain})
    set(labels "dds;integration")
    if(case STREQUAL "mixed")
      set(labels "integration")
    endif()
    set_tests_properties(hosts_${case} PROPERTIES LABELS "${labels}" TIMEOUT 300 RUN_SERIAL TRUE
                                                  SKIP_RETURN_CODE 77)
  endforeach()
  # Link delay between two test hosts through upwash-test-delay (tests/tools; NFQUEUE, no netem
  # here): UDP round trips without and with 5 +- 2 ms, its stop, and delay plus loss. Not `dds`:
  # no DDS in it, so once, from the default vendor's build.
  if(TARGET upwash-test-delay)
    add_test(NAME hosts_delay-shim
             COMMAND ${PROJECT_SOURCE_DIR}/tests/netns-run ${CMAKE_CURRENT_SOURCE_DIR}/delay_test.sh
                     $<TARGET_FILE:upwash-test-delay> ${PROJECT_SOURCE_DIR})
    set_tests_properties(hosts_delay-shim PROPERTIES LABELS "integration" TIMEOUT 60 RUN_SERIAL TRUE)
  endif()
  # The systemd units' start script and flags (deploy/systemd).
  add_test(NAME systemd_start COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/systemd_start_test.sh ${PROJECT_BINARY_DIR}
                                      ${PROJECT_SOURCE_DIR})
  # The recorder under faults, its processes started by hand.
  foreach(case full-disk kill-and-resume)
    math(EXPR domain "${domain} + 1")
    add_test(NAME recorder_${case}
             COMMAND ${PROJECT_SOURCE_DIR}/tests/netns-run ${CMAKE_CURRENT_SOURCE_DIR}/recorder_test.sh
                     ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${case} ${domain})
    set_tests_properties(recorder_${case} PROPERTIES LABELS "dds;integration" TIMEOUT 200 RUN_SERIAL TRUE)
  endforeach()
  # A formation next to participants of the other vendor's build with that vendor's default
  # transports, started before it and while it runs (docs/DDS-NOTES.md, "Foreign participants");
  # `dds`: from each build, so each vendor's formation meets the other vendor. Skipped (77)
  # without the other build.
  math(EXPR domain "${domain} + 1")
  add_test(NAME distributed_foreign-participant
           COMMAND ${PROJECT_SOURCE_DIR}/tests/netns-run ${CMAKE_CURRENT_SOURCE_DIR}/foreign_participant_test.sh
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${domain})
  set_tests_properties(distributed_foreign-participant PROPERTIES LABELS "dds;integration" TIMEOUT 300 RUN_SERIAL TRUE
                                                                  SKIP_RETURN_CODE 77)
endif()
