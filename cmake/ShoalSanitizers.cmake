# SHOAL_SANITIZE: ASan + UBSan on every first-party object (make test-sanitize,
# build-sanitize; only the unit and comm tests are built there).
# SHOAL_FUZZ: the libFuzzer targets of tests/fuzz, with clang (make fuzz,
# build-fuzz): everything compiled with coverage for libFuzzer plus ASan + UBSan.
# Both stop at the first report (-fno-sanitize-recover): a finding fails the run.
# Fast DDS and Fast CDR are Debian's shared libraries, not instrumented.
option(SHOAL_SANITIZE "Build with -fsanitize=address,undefined (make test-sanitize)" OFF)
option(SHOAL_FUZZ "Build the libFuzzer targets (clang; make fuzz)" OFF)

if(SHOAL_SANITIZE OR SHOAL_FUZZ)
  set(shoal_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all
                       -fno-omit-frame-pointer)
  add_compile_options(${shoal_sanitizers})
  add_link_options(-fsanitize=address,undefined)
endif()
if(SHOAL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SHOAL_FUZZ needs clang (libFuzzer): configure with "
                        "CC=clang-14 CXX=clang++-14, as tests/fuzz/smoke.sh does")
  endif()
  # Coverage feedback everywhere; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
