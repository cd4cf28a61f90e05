# `cpack -G DEB` in the build folder makes uscal_<version>_<arch>.deb for Debian 12, which
# installs under /usr with `apt-get install ./uscal_*.deb` (README). Its dependencies are
# the shared libraries the binaries link, found by dpkg-shlibdeps, plus what the studio
# loads at run time and dpkg-shlibdeps cannot see: Qt's platform plugins (xcb) and Mesa's
# OpenGL drivers for the 3-D view.
set(CPACK_PACKAGE_NAME uscal)
set(CPACK_PACKAGE_VENDOR "uscal")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Calibration of tracked freehand 3-D ultrasound probes")
set(CPACK_PACKAGE_DESCRIPTION
  "uscal finds where the B-scan plane of a tracked ultrasound probe sits relative to the \
probe's sensor (six offsets) and the pixel size (two scales), from cheap phantoms, with a \
statement of how good the result is. It reads and writes PLUS sequences and IGSTK and PLUS \
calibration files. The package holds the command line tool uscal and the desktop \
application uscal-studio.")
set(CPACK_PACKAGE_CONTACT "uscal maintainers <uscal@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(USCAL_BUILD_GUI)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, libgl1-mesa-dri")
endif()
include(CPack)
