# Installation and the Debian package a clinic's IT can install.
#
#   cmake --preset release && cmake --build build/release --target package
#
# writes build/release/turmell_<version>_amd64.deb. It holds the GUI and the CLI (the project's
# libraries are static), the translations and device profiles under share/turmell, the desktop
# entry, the icons (SVG and PNG), the AppStream metainfo, man pages generated from the
# programs' own --help, and the docs. docs/development.md ("The Debian package") says how CI
# checks it and which lintian tags are kept.
include(GNUInstallDirs)

set(TURMELL_APP_ID org.turmell.Turmell)
set(TURMELL_DATA_DIR "${CMAKE_INSTALL_DATADIR}/turmell")
set(TURMELL_LINUX_DIR "${PROJECT_SOURCE_DIR}/resources/linux")
set(TURMELL_PACKAGING_DIR "${PROJECT_BINARY_DIR}/packaging")

install(TARGETS turmell-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TURMELL_BUILD_GUI)
  install(TARGETS turmell RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# Translations (also embedded in the programs; the installed copies are loaded first) and the
# device profiles that `--device NAME` finds.
get_property(turmell_qm_files GLOBAL PROPERTY TURMELL_QM_FILES)
install(FILES ${turmell_qm_files} DESTINATION "${TURMELL_DATA_DIR}/translations")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/resources/devices/"
        DESTINATION "${TURMELL_DATA_DIR}/devices" FILES_MATCHING PATTERN "*.json")

# Desktop integration.
if(TURMELL_BUILD_GUI)
  install(FILES "${TURMELL_LINUX_DIR}/${TURMELL_APP_ID}.desktop"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/applications")
  configure_file("${TURMELL_LINUX_DIR}/${TURMELL_APP_ID}.metainfo.xml"
                 "${TURMELL_PACKAGING_DIR}/${TURMELL_APP_ID}.metainfo.xml" @ONLY)
  install(FILES "${TURMELL_PACKAGING_DIR}/${TURMELL_APP_ID}.metainfo.xml"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/metainfo")
  install(FILES "${TURMELL_LINUX_DIR}/icons/${TURMELL_APP_ID}.svg"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps")

  # The PNG sizes are rendered from the SVG at build time (app/tools/RenderIcon.cpp).
  set(icon_sizes 16 24 32 48 64 128 256)
  set(icon_pngs "")
  foreach(size IN LISTS icon_sizes)
    list(APPEND icon_pngs "${TURMELL_PACKAGING_DIR}/icons/${size}x${size}/${TURMELL_APP_ID}.png")
  endforeach()
  add_custom_command(
    OUTPUT ${icon_pngs}
    COMMAND turmell-render-icon "${TURMELL_LINUX_DIR}/icons/${TURMELL_APP_ID}.svg"
            "${TURMELL_PACKAGING_DIR}/icons" ${icon_sizes}
    DEPENDS turmell-render-icon "${TURMELL_LINUX_DIR}/icons/${TURMELL_APP_ID}.svg"
    COMMENT "Rendering the application icon"
    VERBATIM)
  add_custom_target(turmell_icons ALL DEPENDS ${icon_pngs})
  foreach(size IN LISTS icon_sizes)
    install(FILES "${TURMELL_PACKAGING_DIR}/icons/${size}x${size}/${TURMELL_APP_ID}.png"
            DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps")
  endforeach()
endif()

# Man pages from the programs' --help (scripts/make-manpage.sh), compressed as Debian wants.
find_program(TURMELL_GZIP gzip REQUIRED)
set(man_pages "")
macro(turmell_man_page target summary)
  set(page "${TURMELL_PACKAGING_DIR}/man/${target}.1")
  add_custom_command(
    OUTPUT "${page}.gz"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${TURMELL_PACKAGING_DIR}/man"
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
            bash "${PROJECT_SOURCE_DIR}/scripts/make-manpage.sh" $<TARGET_FILE:${target}> ${target}
            ${PROJECT_VERSION} "${summary}" "${page}"
    COMMAND ${TURMELL_GZIP} -9nf "${page}"
    DEPENDS ${target} "${PROJECT_SOURCE_DIR}/scripts/make-manpage.sh"
    COMMENT "Generating the ${target}(1) man page"
    VERBATIM)
  list(APPEND man_pages "${page}.gz")
  install(FILES "${page}.gz" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
endmacro()
turmell_man_page(turmell-cli "scriptable interface to the Turmell-Meter ankle axis software")
if(TURMELL_BUILD_GUI)
  turmell_man_page(turmell "measure the talocrural and subtalar ankle axes (desktop application)")
endif()
add_custom_target(turmell_man_pages ALL DEPENDS ${man_pages})

# Documentation, with the copyright file and the changelog Debian policy asks for.
set(TURMELL_DOC_DIR "${CMAKE_INSTALL_DATADIR}/doc/turmell")
install(FILES "${PROJECT_SOURCE_DIR}/README.md" "${TURMELL_LINUX_DIR}/copyright"
        DESTINATION "${TURMELL_DOC_DIR}")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/docs/" DESTINATION "${TURMELL_DOC_DIR}/docs"
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png" PATTERN "*.svg")
add_custom_command(
  OUTPUT "${TURMELL_PACKAGING_DIR}/changelog.gz"
  COMMAND ${TURMELL_GZIP} -9nc "${TURMELL_LINUX_DIR}/changelog" > "${TURMELL_PACKAGING_DIR}/changelog.gz"
  DEPENDS "${TURMELL_LINUX_DIR}/changelog"
  VERBATIM)
add_custom_target(turmell_changelog ALL DEPENDS "${TURMELL_PACKAGING_DIR}/changelog.gz")
install(FILES "${TURMELL_PACKAGING_DIR}/changelog.gz" DESTINATION "${TURMELL_DOC_DIR}")

# The Debian package.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME turmell)
set(CPACK_PACKAGE_VENDOR "Turmell")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_CONTACT "Turmell developers <packaging@turmell.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "measure the two axes of the ankle in vivo")
# CPack puts the summary on the Description line and indents each line of this extended text.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Turmell is the desktop software for the Turmell-Meter, a portable device
that measures a patient's talocrural and subtalar ankle axes on a bed, on
the floor or in a remote clinic. It calibrates the device's seven draw-wire
sensors and two IMUs, captures trials, fits the two axes with their
uncertainty and the range of motion, keeps patient records in SQLite or on a
PostgreSQL server and writes PDF and CSV reports. The package holds the
desktop application (turmell) and the scriptable command line (turmell-cli),
both with a built-in simulated device.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://turmell.org")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Plugins that the programs load at run time, which dpkg-shlibdeps cannot see: the SQLite driver
# for the records and the X11 platform (in libqt6gui6, found by shlibdeps); the PostgreSQL driver
# for a clinic server and Mesa's drivers for the 3D view are recommended.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6sql6-sqlite")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libqt6sql6-psql, libgl1-mesa-dri")
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
