# What `cmake --install` puts where (GNUInstallDirs), and the .deb that `cpack -G DEB` makes of
# it. Two components: `runtime` (raytrace, raytrace-accuracy, the scenes, the docs, the man
# page, bash completion), which is the .deb, and `bench` (raytrace-bench), which only
# `cmake --install` installs: it links Embree and TBB, which the .deb would then depend on,
# and it is a tool for measuring this build against its source tree (README: Installing).
include(GNUInstallDirs)

install(TARGETS raytrace raytrace-accuracy RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        COMPONENT runtime)
install(TARGETS raytrace-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT bench)
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/raytrace/scenes
        COMPONENT runtime)
# README.md links docs/...: installed side by side, the links still work.
install(FILES README.md DEVELOPERS.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
install(DIRECTORY docs DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

# The man page is raytrace's own --help, made at build time by help2man (optional: without
# it the build goes on and installs no man page).
find_program(RT_HELP2MAN help2man)
find_program(RT_GZIP gzip)
if(RT_HELP2MAN AND RT_GZIP)
  set(RT_MAN_PAGE ${CMAKE_CURRENT_BINARY_DIR}/raytrace.1)
  add_custom_command(
    OUTPUT ${RT_MAN_PAGE}.gz
    COMMAND ${RT_HELP2MAN} --no-info --section=1 --version-string=${PROJECT_VERSION}
            "--name=render the Codermind tutorial's sphere scenes with a Vulkan compute shader"
            --output=${RT_MAN_PAGE} $<TARGET_FILE:raytrace>
    # -n: no time stamp in the archive, so the same build gives the same bytes.
    COMMAND ${RT_GZIP} -9nf ${RT_MAN_PAGE}
    DEPENDS raytrace
    COMMENT "help2man raytrace --help -> raytrace.1.gz"
    VERBATIM)
  add_custom_target(raytrace_man_page ALL DEPENDS ${RT_MAN_PAGE}.gz)
  install(FILES ${RT_MAN_PAGE}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
else()
  message(STATUS "help2man not found: no man page is made or installed (apt install help2man)")
endif()

# bash-completion's own folder, taken relative to its prefix so that it follows ours
# (`--prefix /tmp/x` installs to /tmp/x/share/bash-completion/completions).
set(RT_COMPLETIONS_DIR ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
pkg_get_variable(RT_BASH_COMPLETIONS bash-completion completionsdir)
pkg_get_variable(RT_BASH_COMPLETION_PREFIX bash-completion prefix)
if(RT_BASH_COMPLETIONS AND RT_BASH_COMPLETION_PREFIX)
  cmake_path(IS_PREFIX RT_BASH_COMPLETION_PREFIX "${RT_BASH_COMPLETIONS}" NORMALIZE under)
  if(under)
    cmake_path(RELATIVE_PATH RT_BASH_COMPLETIONS BASE_DIRECTORY "${RT_BASH_COMPLETION_PREFIX}"
               OUTPUT_VARIABLE RT_COMPLETIONS_DIR)
  else()
    set(RT_COMPLETIONS_DIR ${RT_BASH_COMPLETIONS})
  endif()
endif()
install(FILES completions/raytrace.bash RENAME raytrace DESTINATION ${RT_COMPLETIONS_DIR}
        COMPONENT runtime)

# ---- the .deb: cpack -G DEB (or cpack --config CPackConfig.cmake) in the build folder ------
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME raytrace)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "raytrace developers <raytrace@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "sphere ray tracer of the Codermind tutorial on Vulkan compute, with a CPU twin")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Renders the scenes of the Codermind ray tracing tutorial, part 1 (spheres, point\n\
lights, Lambert shading, hard shadows, mirrors) with a GLSL compute shader on any\n\
Vulkan device, or with a CPU reference that computes the very same bytes. Writes\n\
TGA or PNG, to a file or standard output; --preview shows a window that follows\n\
the scene file.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# Depends: what dpkg-shlibdeps (dpkg-dev) finds the binaries linked against, by Debian's names,
# after the Vulkan loader, which vulkan_raii.hpp opens with dlopen (so no linker sees it).
set(CPACK_DEBIAN_PACKAGE_DEPENDS libvulkan1)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The Vulkan driver is not linked: lavapipe (or a GPU's driver) is found by the loader.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS mesa-vulkan-drivers)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS vulkan-validationlayers)  # for --validate
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
include(CPack)
