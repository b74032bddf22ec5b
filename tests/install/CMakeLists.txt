# tests/install: the programs as installed (docs/DESIGN.md section 10). Label "install".
#
# version_test: --version of every program of the build tree.
# install_test: `cmake --install` into a scratch prefix, then the paper scenario run from there
#   (upwash-lab sim, upwash-launch) with the source and build trees hidden.
# package_test: `cpack -G DEB`, its name, Depends and file list, installed by dpkg into a scratch
#   root, the paper scenario run from there (upwash-lab, upwash-launch) with the trees hidden.
# The last two run inside tests/netns-run (a private mount and network namespace: the trees are
# hidden by mounts only it sees; no DDS packet leaves the machine), each on its own DDS domain.
get_property(_programs GLOBAL PROPERTY UPWASH_PROGRAMS)
set(_program_files "")
foreach(_p ${_programs})
  list(APPEND _program_files $<TARGET_FILE:${_p}>)
endforeach()
set(_vendor none)
if(UPWASH_BUILD_DDS)
  set(_vendor ${UPWASH_DDS_VENDOR})
endif()

# (A build without programs, tests/run's sanitizer build, has nothing to ask.)
if(_programs)
  add_test(NAME install.version
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/version_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION} ${_vendor}
                   ${_program_files})
  set_tests_properties(install.version PROPERTIES LABELS "install" TIMEOUT 60)
endif()

if(UPWASH_BUILD_DDS)
  add_test(NAME install.tree
           COMMAND ${PROJECT_SOURCE_DIR}/tests/netns-run ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${_vendor} 171 ${_programs})
  add_test(NAME install.package
           COMMAND ${PROJECT_SOURCE_DIR}/tests/netns-run ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${_vendor} 172 ${_programs})
  set_tests_properties(install.tree install.package PROPERTIES LABELS "install;dds" TIMEOUT 600 RUN_SERIAL TRUE)
endif()
