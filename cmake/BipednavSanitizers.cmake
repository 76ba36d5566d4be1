# Sanitizer and fuzzing builds (scripts/sanitize.sh, scripts/fuzz.sh):
#   -DBIPEDNAV_SANITIZE=address,undefined  every target compiled and linked with these sanitizers
#                                          (GCC or clang); a report aborts the program
#   -DBIPEDNAV_FUZZ=ON                     the libFuzzer targets under fuzz/ (clang only); every
#                                          target gets coverage instrumentation, and the
#                                          sanitizers default to address,undefined
set(BIPEDNAV_SANITIZE "" CACHE STRING "Sanitizers for every bipednav target, e.g. address,undefined")
option(BIPEDNAV_FUZZ "Build the libFuzzer targets under fuzz/ (clang)" OFF)

if(BIPEDNAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BIPEDNAV_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  if(NOT BIPEDNAV_SANITIZE)
    set(BIPEDNAV_SANITIZE address,undefined)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(BIPEDNAV_SANITIZE)
  add_compile_options(-fsanitize=${BIPEDNAV_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${BIPEDNAV_SANITIZE})
  message(STATUS "bipednav: sanitizers ${BIPEDNAV_SANITIZE}")
endif()
