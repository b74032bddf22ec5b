# The install layout (docs/DESIGN.md section 10: PREFIX/bin, PREFIX/share/upwash), and the build
# tree's mirror of it, so that a program finds its data the same way in both: `../share/upwash`
# from its own folder (common/program, paths.hpp). Nothing installed holds a path of the source or
# build tree.
set(UPWASH_INSTALL_BINDIR bin)
set(UPWASH_INSTALL_DATADIR share/upwash)
set(UPWASH_DATA_FROM_PROGRAM_DIR ../share/upwash)  # UPWASH_INSTALL_DATADIR seen from UPWASH_INSTALL_BINDIR
# What share/upwash holds: NAME=SOURCE_FOLDER (relative to the source tree).
set(UPWASH_DATA_FOLDERS scenarios=deploy/scenarios dds=deploy/dds deployments=deploy/deployments
    systemd=deploy/systemd plots=services/lab/plots)

# upwash_install_program(TARGET): installs a program into PREFIX/bin.
function(upwash_install_program target)
  install(TARGETS ${target} RUNTIME DESTINATION ${UPWASH_INSTALL_BINDIR})
  set_property(GLOBAL APPEND PROPERTY UPWASH_PROGRAMS ${target})
endfunction()

# The data folders: installed as copies; in the build tree, symbolic links into the source tree at
# build/services/share/upwash (the programs are in build/services/<folder>/, so `../share/upwash`
# from any of them is that folder), made at configure time.
get_filename_component(_upwash_build_data "${PROJECT_BINARY_DIR}/services/any/${UPWASH_DATA_FROM_PROGRAM_DIR}" ABSOLUTE)
file(MAKE_DIRECTORY ${_upwash_build_data})
foreach(_entry ${UPWASH_DATA_FOLDERS})
  string(REPLACE "=" ";" _entry "${_entry}")
  list(GET _entry 0 _name)
  list(GET _entry 1 _source)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${_source}/ DESTINATION ${UPWASH_INSTALL_DATADIR}/${_name}
          USE_SOURCE_PERMISSIONS PATTERN "__pycache__" EXCLUDE)  # systemd/upwash-start stays executable
  if(NOT EXISTS ${_upwash_build_data}/${_name})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${_source} ${_upwash_build_data}/${_name} SYMBOLIC)
  endif()
endforeach()

# upwash_link_siblings(TARGET): in the build tree, links every other installed program beside
# TARGET (as they are in PREFIX/bin), for a program that starts the others (upwash-launch).
# Call after every upwash_install_program.
function(upwash_link_siblings target)
  get_property(_programs GLOBAL PROPERTY UPWASH_PROGRAMS)
  list(REMOVE_ITEM _programs ${target})
  get_target_property(_dir ${target} BINARY_DIR)  # where its program is built (no output directory is set)
  set(_links "")
  set(_commands "")
  foreach(_p ${_programs})
    set(_link ${_dir}/${_p})  # a program's target is named as its file
    list(APPEND _links ${_link})
    list(APPEND _commands COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:${_p}> ${_link})
  endforeach()
  add_custom_command(OUTPUT ${_links} ${_commands} DEPENDS ${_programs} ${target}
                     COMMENT "Linking the programs ${target} starts beside it" VERBATIM)
  add_custom_target(${target}-siblings ALL DEPENDS ${_links})
endfunction()
