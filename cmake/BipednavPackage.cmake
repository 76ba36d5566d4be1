# The Debian package (CPack DEB): `cpack -G DEB` in the build folder, or scripts/package.sh,
# writes bipednav_VERSION_ARCH.deb holding what `cmake --install` installs, under /usr. Its
# Depends field comes from dpkg-shlibdeps on the program (the Debian 12 runtime libraries it
# links: MuJoCo, PCL, NLopt, OSMesa, FFmpeg, ...); Recommends names python3-matplotlib.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME bipednav)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "simulation-in-the-loop testbed for bipedal robot navigation (Digit in MuJoCo)")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
  "bipednav runs a simulated Digit humanoid with depth cameras and a VLP-16 LiDAR in MuJoCo, and "
  "the whole navigation stack of 'Real-Time Navigation for Bipedal Robots in Dynamic Environments' "
  "(filtering, RANSAC ground segmentation, layered costmaps, LOAM, D* Lite, TEB) in one process. "
  "Includes the robot models and example scenarios (/usr/share/bipednav).")
set(BIPEDNAV_PACKAGE_MAINTAINER "bipednav developers" CACHE STRING
  "Maintainer field of the Debian package (Name <email>)")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${BIPEDNAV_PACKAGE_MAINTAINER})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# `bipednav run --card` draws with matplotlib (share/bipednav/tools/card/run_card.py); only then.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS python3-matplotlib)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
include(CPack)
