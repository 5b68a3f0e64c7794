# libFuzzer targets (clang only; tests/CMakeLists.txt includes this file for clang builds).
# Off by default: tools/run-fuzz.sh configures build-fuzz/ with AMTCAL_BUILD_FUZZ=ON and
# instruments the tcu library for coverage, then runs each target for a bounded time.
option(AMTCAL_BUILD_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(AMTCAL_BUILD_FUZZ)
  set(_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  target_compile_options(amtcal_tcu PRIVATE ${_fuzz_flags})
  add_executable(fuzz_can_rx fuzz_can_rx.cpp)
  target_link_libraries(fuzz_can_rx PRIVATE amtcal::tcu)
  target_compile_options(fuzz_can_rx PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(fuzz_can_rx PRIVATE -fsanitize=fuzzer,address,undefined)
  amtcal_host_flags(fuzz_can_rx)

  # The MDF4 reader's sources directly: the fuzz build is tcu-only, without the calib library.
  find_package(ZLIB REQUIRED)
  set(_mdf4_dir ${PROJECT_SOURCE_DIR}/calib)
  add_executable(fuzz_mdf4 fuzz_mdf4.cpp ${_mdf4_dir}/src/formats/mdf4_blocks.cpp ${_mdf4_dir}/src/formats/mdf4_reader.cpp)
  target_include_directories(fuzz_mdf4 PRIVATE ${_mdf4_dir}/include)
  target_link_libraries(fuzz_mdf4 PRIVATE ZLIB::ZLIB)
  target_compile_options(fuzz_mdf4 PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(fuzz_mdf4 PRIVATE -fsanitize=fuzzer,address,undefined)
  amtcal_host_flags(fuzz_mdf4)
endif()
