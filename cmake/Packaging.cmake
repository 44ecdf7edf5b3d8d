# `cpack -G DEB` in the build tree: build/shoal_<version>_<arch>.deb holding
# what `cmake --install` installs, under /usr. Its library dependencies come
# from dpkg-shlibdeps (dpkg-dev) reading the programs, so they follow the
# Debian release the package is built on instead of a list kept by hand.
set(CPACK_PACKAGE_NAME shoal)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "Shoal")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "runtime for troops of small differential-drive robots over DDS")
set(CPACK_PACKAGE_DESCRIPTION
    "Shoal runs swarms of e-puck class robots moving in troops, one process per robot,\n"
    "over eProsima Fast DDS: the shoal launcher, the shoal-sim kinematic simulator,\n"
    "shoal-agent and shoal-coordinator, with Fast DDS profiles and built-in scenarios.")
string(JOIN "" CPACK_PACKAGE_DESCRIPTION ${CPACK_PACKAGE_DESCRIPTION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(SHOAL_PACKAGE_MAINTAINER "Shoal developers <dev@shoal.invalid>"
    CACHE STRING "Maintainer field of the .deb")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${SHOAL_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Not a library the programs link: `shoal run` starts /usr/bin/fast-discovery-server
# itself from 48 agent processes on (--discovery auto).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fastdds-tools")

include(CPack)
