# Install rules and the Debian package (CPack). The installed tree is relocatable: the
# programs find the resources and each other relative to their own files, so
#   cmake --install build --prefix <any>        or        cpack -G DEB (in build/)
# give a tree that runs wherever it is put (tests/cli/test_install.cpp moves one).

# The man page is generated from the help texts at build time (cmake/GenerateManPage.cmake).
set(SPINSCAPE_MAN_PAGE ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_MANDIR}/man1/spinscape.1)
add_custom_command(OUTPUT ${SPINSCAPE_MAN_PAGE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_MANDIR}/man1
  COMMAND ${CMAKE_COMMAND} -DSPINSCAPE=$<TARGET_FILE:spinscape> -DOUTPUT=${SPINSCAPE_MAN_PAGE}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_LIST_DIR}/GenerateManPage.cmake
  DEPENDS spinscape spinscape-studio ${CMAKE_CURRENT_LIST_DIR}/GenerateManPage.cmake
  COMMENT "Generating the spinscape(1) man page from the help texts" VERBATIM)
add_custom_target(spinscape_man_page ALL DEPENDS ${SPINSCAPE_MAN_PAGE})

install(TARGETS spinscape RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS spinscape-studio RUNTIME DESTINATION ${SPINSCAPE_STUDIO_DIR})
if(TARGET spinscape-mpi)  # SPINSCAPE_MPI: exec'd by bin/spinscape under mpirun/srun
  install(TARGETS spinscape-mpi RUNTIME DESTINATION ${SPINSCAPE_STUDIO_DIR})
endif()
install(DIRECTORY ${SPINSCAPE_RESOURCE_DIR}/ DESTINATION ${SPINSCAPE_RESOURCE_SUBDIR}
        PATTERN desktop EXCLUDE)
install(FILES ${SPINSCAPE_RESOURCE_DIR}/desktop/spinscape.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${SPINSCAPE_RESOURCE_DIR}/desktop/spinscape.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${SPINSCAPE_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${CMAKE_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/spinscape
        RENAME copyright)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME spinscape)
set(CPACK_PACKAGE_VENDOR "Spinscape")
set(CPACK_PACKAGE_CONTACT "Spinscape maintainers <maintainers@spinscape.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Nonlinear flight dynamics workstation: equilibria, bifurcations, simulation")
set(CPACK_PACKAGE_DESCRIPTION
    "Computes the equilibrium surfaces of an aircraft's equations of motion by numerical
continuation, labels their stability, finds folds and Hopf points, follows them through a
second control to draw catastrophe maps, and confirms them by time simulation.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Dependencies from the binaries themselves (dpkg-shlibdeps), so the list is never stale.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://spinscape.invalid")
include(CPack)
