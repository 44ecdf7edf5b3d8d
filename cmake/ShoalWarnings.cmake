# shoal::warnings: the project's warning set, as an interface target every
# first-party target links. Generated and third-party code does not link it.
add_library(shoal_warnings INTERFACE)
add_library(shoal::warnings ALIAS shoal_warnings)
target_compile_options(shoal_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(SHOAL_WERROR)
  target_compile_options(shoal_warnings INTERFACE -Werror)
endif()
# Reproducible floating point: the in-process and multi-process runs must give
# bit-identical results, so no fused multiply-add contraction and no -march=native.
add_compile_options(-ffp-contract=off)
