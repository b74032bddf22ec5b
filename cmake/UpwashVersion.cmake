# upwash_write_build_info(OUTPUT): writes the header behind --version (common/program), with the
# project's version, the DDS vendor and its version, and the git revision of the source tree.
#
# Everything is captured at configure time; the header is rewritten only when a value changes,
# so an unchanged tree rebuilds nothing. The revision is the source tree's HEAD commit ("unknown"
# when the source tree is not the top of a git checkout, e.g. an unpacked tarball); CMake
# reconfigures when HEAD moves, so the revision follows commits and checkouts. Local edits are
# not marked: the revision names the commit the build started from.
function(upwash_write_build_info output)
  set(UPWASH_GIT_REVISION "unknown")
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse --show-toplevel --git-dir
                            --short=12 HEAD
                    OUTPUT_VARIABLE _git_out RESULT_VARIABLE _git_rc ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(_git_rc EQUAL 0)
      string(REPLACE "\n" ";" _git_out "${_git_out}")
      list(GET _git_out 0 _top)
      list(GET _git_out 1 _git_dir)
      list(GET _git_out 2 _rev)
      get_filename_component(_git_dir "${_git_dir}" ABSOLUTE BASE_DIR ${PROJECT_SOURCE_DIR})
      file(REAL_PATH "${_top}" _top)
      file(REAL_PATH "${PROJECT_SOURCE_DIR}" _src)
      if(_top STREQUAL _src)
        set(UPWASH_GIT_REVISION "${_rev}")
        foreach(_moves HEAD logs/HEAD)
          if(EXISTS "${_git_dir}/${_moves}")
            set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_git_dir}/${_moves}")
          endif()
        endforeach()
      endif()
    endif()
  endif()

  # Recorded by the DDS backend (common/dds/<vendor>/CMakeLists.txt) from its find_package.
  set(UPWASH_BUILD_DDS_VENDOR "none")
  set(UPWASH_BUILD_DDS_VERSION "")
  if(UPWASH_BUILD_DDS)
    set(UPWASH_BUILD_DDS_VENDOR "${UPWASH_DDS_VENDOR}")
    get_property(UPWASH_BUILD_DDS_VERSION GLOBAL PROPERTY UPWASH_DDS_VENDOR_VERSION)
    if(NOT UPWASH_BUILD_DDS_VERSION)
      message(FATAL_ERROR "upwash: the ${UPWASH_DDS_VENDOR} backend did not record its version "
                          "(set_property(GLOBAL PROPERTY UPWASH_DDS_VENDOR_VERSION ...))")
    endif()
  endif()
  configure_file(${PROJECT_SOURCE_DIR}/cmake/upwash_build_info.hpp.in ${output} @ONLY)
  string(STRIP "${UPWASH_BUILD_DDS_VENDOR} ${UPWASH_BUILD_DDS_VERSION}" _dds)
  message(STATUS "upwash: version ${PROJECT_VERSION}, DDS ${_dds}, git ${UPWASH_GIT_REVISION}")
endfunction()
