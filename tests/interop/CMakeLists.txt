# A plain Fast DDS 2.9 program, not Shoal: Shoal's types generated without
# TypeObjects, and a type of its own. It links no Shoal library (Shoal's types
# under the same names would be an ODR violation), only Fast DDS.
shoal_idl_target(shoal_idl_plain ${PROJECT_SOURCE_DIR}/idl/shoal.idl PLAIN)
shoal_idl_target(foreign_idl ${CMAKE_CURRENT_SOURCE_DIR}/hello.idl PLAIN)
add_executable(shoal-test-foreign-fastdds foreign_fastdds.cpp)
target_link_libraries(shoal-test-foreign-fastdds PRIVATE shoal_idl_plain foreign_idl shoal::warnings)

# An Eclipse Cyclone DDS 0.10 program (C API), neither Shoal nor Fast DDS:
# Shoal's types as Cyclone's idlc compiles idl/shoal.idl at build time, with
# no XTypes type information (-t), as Shoal announces none. It links only
# Cyclone's library and idlc's output.
enable_language(C)
find_package(CycloneDDS REQUIRED)
idlc_generate(TARGET shoal_idl_cyclone_sources FILES ${PROJECT_SOURCE_DIR}/idl/shoal.idl
              DEFAULT_EXTENSIBILITY final NO_TYPE_INFO)
# A library of its own, so that idlc's code builds without the project's warning set.
add_library(shoal_idl_cyclone STATIC)
target_link_libraries(shoal_idl_cyclone PRIVATE shoal_idl_cyclone_sources PUBLIC CycloneDDS::ddsc)
target_include_directories(shoal_idl_cyclone PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
add_executable(shoal-test-cyclone cyclone_reader.c)
target_link_libraries(shoal-test-cyclone PRIVATE shoal_idl_cyclone shoal::warnings)

# A Fast DDS program with DDS-Security on and a CA of its own (keys from
# make_stranger_keys.sh, the openssl CLI): it tries to authenticate every
# participant on the domain. Like shoal-test-foreign-fastdds, only Fast DDS.
add_executable(shoal-test-secure-stranger secure_stranger.cpp)
target_link_libraries(shoal-test-secure-stranger PRIVATE shoal_idl_plain foreign_idl shoal::warnings)
