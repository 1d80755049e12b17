# libFuzzer targets, one per reader (SGSOFT_BUILD_FUZZERS=ON, clang): fuzz_off, fuzz_obj, ...
# scripts/fuzz.sh builds them, makes the seed corpora and runs them all.
set(SGSOFT_FUZZ_TARGETS off obj ply pcd integer_files model json_config binary_caches descriptor_file)
foreach(target ${SGSOFT_FUZZ_TARGETS})
  add_executable(fuzz_${target} fuzz_target.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE SGSOFT_FUZZ_TARGET="${target}")
  target_link_libraries(fuzz_${target} PRIVATE sgsoft_fuzz_readers)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# Seed corpora: small valid files of every kind, written by the library and by PCL.
add_executable(make_fuzz_seeds make_fuzz_seeds.cpp)
target_link_libraries(make_fuzz_seeds PRIVATE sgsoft_test_support)
