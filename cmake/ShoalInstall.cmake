# The installed layout, and the same layout in the build tree, so that one
# lookup rule (comm/data_dirs.h: <executable>/../share/shoal/<kind>) serves
# build/bin/shoal and <prefix>/bin/shoal alike, and nothing compiled in names
# the source tree.
include(GNUInstallDirs)

set(SHOAL_DATA_SUBDIR ${CMAKE_INSTALL_DATADIR}/shoal)

# Build tree: build/share/shoal/{profiles,scenarios} are links to the sources,
# so an edited profile or scenario takes effect without a rebuild.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/${SHOAL_DATA_SUBDIR})
foreach(pair "profiles;deploy/profiles" "scenarios;scenarios")
  list(GET pair 0 kind)
  list(GET pair 1 source)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${source} ${CMAKE_BINARY_DIR}/${SHOAL_DATA_SUBDIR}/${kind}
       SYMBOLIC)
endforeach()

# Only the four programs: test and bench binaries stay in the build tree.
install(TARGETS shoal shoal-sim shoal-agent shoal-coordinator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/profiles/ DESTINATION ${SHOAL_DATA_SUBDIR}/profiles
        FILES_MATCHING PATTERN "*.xml")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${SHOAL_DATA_SUBDIR}/scenarios
        FILES_MATCHING PATTERN "*.yaml")
# README.md keeps its links (docs/method.md, docs/images/...) working.
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
        FILES_MATCHING PATTERN "*.md" PATTERN "*.svg")
