# `cpack -G DEB` in a build folder: one Debian package per DDS vendor (docs/DESIGN.md section 10).
#
# The package is named for its vendor (upwash-fastdds, upwash-cyclonedds) and installs under
# /opt/upwash-<vendor>/ only, so both can be installed on one host (a mixed-vendor formation needs
# both) without two packages owning one path; the programs keep their names, and a user picks a
# vendor by PATH or by full path. Depends are what dpkg-shlibdeps finds the programs linked
# against (the vendor's runtime libraries, yaml-cpp, the C++ runtime).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME upwash-${UPWASH_DDS_VENDOR})
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "upwash maintainers <upwash@invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "extremum seeking for close-formation flight as DDS services (${UPWASH_DDS_VENDOR})")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
       "upwash-launch runs a formation scenario as separate DDS processes (one per aircraft, one ESC "
       "per follower, the wake-field service, clock and recorder); upwash-lab runs it offline. Built "
       "with ${UPWASH_DDS_VENDOR}; installs under /opt/upwash-${UPWASH_DDS_VENDOR}.")
set(CPACK_PACKAGING_INSTALL_PREFIX /opt/upwash-${UPWASH_DDS_VENDOR})
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_NAME ${CPACK_PACKAGE_NAME})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-matplotlib")  # upwash-lab's figures, run folders' PNGs
include(CPack)
