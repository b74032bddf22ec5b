# Test-only programs the integration tests run (not installed).
#
# upwash-test-delay (nfq_delay.c): link delay for tests/integration/hosts.sh's test hosts through
# NFQUEUE, this kernel having no netem. Built only where libnetfilter_queue is found (pkg-config;
# tests/run installs libnetfilter-queue-dev); without it the tests that need it are not defined.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(NFQ QUIET IMPORTED_TARGET libnetfilter_queue)
endif()
if(NFQ_FOUND)
  add_executable(upwash-test-delay nfq_delay.c)
  upwash_target_defaults(upwash-test-delay)
  target_link_libraries(upwash-test-delay PRIVATE PkgConfig::NFQ)
else()
  message(STATUS "libnetfilter_queue not found (pkg-config): no upwash-test-delay, no hosts_delay-shim test")
endif()
