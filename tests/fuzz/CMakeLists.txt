# libFuzzer targets (clang only; tests/CMakeLists.txt includes this file for clang builds).
# Off by default: tools/run-fuzz.sh configures build-fuzz/ with AMTCAL_BUILD_FUZZ=ON (and
# AMTCAL_TCU_ONLY=ON, so nothing else is built), then runs each target for a bounded time.
#   fuzz_can_rx          the TCU's CAN receive path and signal codec (tcu library)
#   fuzz_config_toml     job configs and scenarios (ConfigFile: toml++ and the typed accessors)
#   fuzz_calibration_csv the actuator calibration CSV
#   fuzz_map_csv         the trajectory map CSV
#   fuzz_trace_csv       the CSV shift trace
#   fuzz_mdf4            the MDF4 reader (blocks, links, conversions, DZ)
# The host readers are compiled from their calib sources into one small instrumented library
# here: they need only the tcu headers and toml++, not the SiL, plant or optimizers.
option(AMTCAL_BUILD_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(AMTCAL_BUILD_FUZZ)
  set(_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  target_compile_options(amtcal_tcu PRIVATE ${_fuzz_flags})

  find_package(tomlplusplus REQUIRED CONFIG)
  set(_calib ${PROJECT_SOURCE_DIR}/calib)
  add_library(amtcal_fuzz_readers STATIC
    ${_calib}/src/formats/actuator_calibration_csv.cpp
    ${_calib}/src/formats/config.cpp
    ${_calib}/src/formats/csv_text.cpp
    ${_calib}/src/formats/input_file.cpp
    ${_calib}/src/formats/map_csv.cpp
    ${_calib}/src/formats/parse_number.cpp
    ${_calib}/src/formats/trace_csv.cpp)
  target_include_directories(amtcal_fuzz_readers PUBLIC ${_calib}/include)
  target_link_libraries(amtcal_fuzz_readers PUBLIC amtcal::tcu PRIVATE tomlplusplus::tomlplusplus)
  target_compile_options(amtcal_fuzz_readers PRIVATE ${_fuzz_flags})
  amtcal_host_flags(amtcal_fuzz_readers)

  foreach(target fuzz_can_rx fuzz_config_toml fuzz_calibration_csv fuzz_map_csv fuzz_trace_csv)
    add_executable(${target} ${target}.cpp)
    if(target STREQUAL fuzz_can_rx)
      target_link_libraries(${target} PRIVATE amtcal::tcu)
    else()
      target_link_libraries(${target} PRIVATE amtcal_fuzz_readers)
    endif()
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    amtcal_host_flags(${target})
  endforeach()

  # The MDF4 reader's sources directly (it needs only zlib, not the other readers).
  find_package(ZLIB REQUIRED)
  add_executable(fuzz_mdf4 fuzz_mdf4.cpp ${_calib}/src/formats/mdf4_blocks.cpp ${_calib}/src/formats/mdf4_reader.cpp)
  target_include_directories(fuzz_mdf4 PRIVATE ${_calib}/include)
  target_link_libraries(fuzz_mdf4 PRIVATE ZLIB::ZLIB)
  target_compile_options(fuzz_mdf4 PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(fuzz_mdf4 PRIVATE -fsanitize=fuzzer,address,undefined)
  amtcal_host_flags(fuzz_mdf4)
endif()
