# libFuzzer targets (clang only), built by scripts/fuzz into build-fuzz/ with
#   -DFDCMAC_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++-14
# The top-level CMakeLists instruments everything with ASan/UBSan when the option is on, and
# lib/CMakeLists.txt the library's files these targets run with libFuzzer's coverage
# (fuzzer-no-link); each target here has that coverage too and links libFuzzer's main.
foreach(target fuzz_config fuzz_csv fuzz_compare fuzz_path_file fuzz_urdf)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE fdcmac::core fdcmac_warnings)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
