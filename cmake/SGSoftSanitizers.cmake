# Optional instrumented builds (see CONTRIBUTING.md, "Sanitizers and fuzzing").
#   SGSOFT_SANITIZE:      AddressSanitizer + UndefinedBehaviorSanitizer on everything built here;
#                         undefined behaviour aborts, so a test that triggers it fails.
#   SGSOFT_BUILD_FUZZERS: the libFuzzer targets in fuzz/ (clang only); the library gets
#                         coverage instrumentation so that the fuzzers can see inside the readers.
option(SGSOFT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SGSOFT_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)

set(SGSOFT_SANITIZER_FLAGS "")
if(SGSOFT_SANITIZE OR SGSOFT_BUILD_FUZZERS)
  set(SGSOFT_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  # UBSan's vptr check needs the run-time type information of every class it sees, and the
  # Debian builds of PCL, VTK and LibTorch are not instrumented: leave it to those projects.
  list(APPEND SGSOFT_SANITIZER_FLAGS -fno-sanitize=vptr)
  add_compile_options(${SGSOFT_SANITIZER_FLAGS})
  add_link_options(${SGSOFT_SANITIZER_FLAGS})
endif()
# The same flags as one string, for projects built against an instrumented install (the consumer test).
string(REPLACE ";" " " SGSOFT_SANITIZER_FLAGS_STRING "${SGSOFT_SANITIZER_FLAGS}")
if(SGSOFT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SGSOFT_BUILD_FUZZERS needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Translation units that include CGAL leave out UBSan's bool check: CGAL 5.5's
# Eigen_sparse_matrix::swap (used by the heat method) swaps a bool member its constructor leaves
# uninitialised ("load of value 190, which is not a valid value for type bool", in std::swap).
set(SGSOFT_CGAL_UBSAN_FLAGS "")
if(SGSOFT_SANITIZE OR SGSOFT_BUILD_FUZZERS)
  set(SGSOFT_CGAL_UBSAN_FLAGS -fno-sanitize=bool)
endif()
function(sgsoft_cgal_sources)
  if(SGSOFT_CGAL_UBSAN_FLAGS)
    set_property(SOURCE ${ARGN} APPEND PROPERTY COMPILE_OPTIONS ${SGSOFT_CGAL_UBSAN_FLAGS})
  endif()
endfunction()
