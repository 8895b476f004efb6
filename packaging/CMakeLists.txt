# Installation layout and the Debian package (cpack -G DEB, from the build folder).
set(FJ_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/fingerjoint)
set(FJ_DOC_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/doc/fingerjoint)

install(FILES org.fingerjoint.FingerJoint.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES org.fingerjoint.FingerJoint.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/fingerjoint.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
foreach(size 16 32 48 64 128 256)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/fingerjoint_${size}.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps RENAME fingerjoint.png)
endforeach()

# Man pages, gzipped as Debian policy wants.
find_program(GZIP_EXECUTABLE gzip REQUIRED)
foreach(page fingerjoint.1 fingerjoint-cli.1)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${page}.gz
    COMMAND ${GZIP_EXECUTABLE} -9n -c ${CMAKE_CURRENT_SOURCE_DIR}/man/${page} > ${CMAKE_CURRENT_BINARY_DIR}/${page}.gz
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/man/${page} VERBATIM)
  list(APPEND FJ_MAN_PAGES ${CMAKE_CURRENT_BINARY_DIR}/${page}.gz)
endforeach()
add_custom_target(fj_man_pages ALL DEPENDS ${FJ_MAN_PAGES})
install(FILES ${FJ_MAN_PAGES} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# A sample frame and its empty table, made by the generator at build time, for trying the CLI on
# an installed system (`fingerjoint-cli detect --background .../background.png .../hand.png`).
set(FJ_SAMPLE_DIR ${CMAKE_CURRENT_BINARY_DIR}/sample)
add_custom_command(OUTPUT ${FJ_SAMPLE_DIR}/images/0001.png ${FJ_SAMPLE_DIR}/backgrounds/0001.png
  COMMAND fingerjoint-cli synth --count 1 --seed 7 --size 1024x768 --table dark --touching 0 --overwrite --out ${FJ_SAMPLE_DIR}
  DEPENDS fingerjoint-cli VERBATIM)
add_custom_target(fj_sample ALL DEPENDS ${FJ_SAMPLE_DIR}/images/0001.png)
install(FILES ${FJ_SAMPLE_DIR}/images/0001.png DESTINATION ${FJ_DATA_INSTALL_DIR}/samples RENAME hand.png)
install(FILES ${FJ_SAMPLE_DIR}/backgrounds/0001.png DESTINATION ${FJ_DATA_INSTALL_DIR}/samples RENAME background.png)

# Debian copyright file and changelog.
configure_file(copyright.in ${CMAKE_CURRENT_BINARY_DIR}/copyright @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/copyright DESTINATION ${FJ_DOC_INSTALL_DIR})
string(TIMESTAMP FJ_CHANGELOG_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
configure_file(changelog.in ${CMAKE_CURRENT_BINARY_DIR}/changelog @ONLY)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz
  COMMAND ${GZIP_EXECUTABLE} -9n -c ${CMAKE_CURRENT_BINARY_DIR}/changelog > ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz
  DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/changelog VERBATIM)
add_custom_target(fj_changelog ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz DESTINATION ${FJ_DOC_INSTALL_DIR}
        RENAME changelog.Debian.gz)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME fingerjoint)
set(CPACK_PACKAGE_VENDOR "The FingerJoint developers")
set(CPACK_PACKAGE_CONTACT "The FingerJoint developers <fingerjoint@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "finger joint detection for autonomous ultrasound scans")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "FingerJoint finds the hand, the fingertips, the gaps between the
fingers and the MCP, PIP and DIP joints of all five fingers in top-down
camera images, guides the patient until the hand is still, triangulates the
joints from a stereo camera and hands a robot arm the ultrasound probe's
targets. It also labels ground truth and evaluates the detector's accuracy
and speed.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${PROJECT_HOMEPAGE_URL}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_PACKAGE_FILE_NAME_DEB_DEFAULT ON)
set(CPACK_OUTPUT_FILE_PREFIX ${CMAKE_BINARY_DIR}/package)
include(CPack)
