# Host dependencies, all from Debian 12 packages (tools/install-deps.sh installs them).
# Each lookup uses the package's own CMake config (or pkg-config where the package ships
# no config) and stops configure with the name of the Debian package to install.

macro(amtcal_require found_var what debian_package)
  if(NOT ${found_var})
    message(FATAL_ERROR
      "amtcal: ${what} not found. Install the Debian package '${debian_package}' "
      "(run tools/install-deps.sh, which installs every dependency).")
  endif()
endmacro()

find_package(Eigen3 3.4 QUIET NO_MODULE)
amtcal_require(Eigen3_FOUND "Eigen3 >= 3.4" "libeigen3-dev")

find_package(SUNDIALS 6.4 QUIET COMPONENTS cvode arkode nvecserial sunmatrixdense sunlinsoldense)
amtcal_require(SUNDIALS_FOUND "SUNDIALS >= 6.4 (CVODE)" "libsundials-dev")

# Pin the C++ flavour of NLopt: a plain find_package(NLopt) may pick the C-only config.
find_package(NLopt QUIET CONFIG PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)
if(NOT TARGET NLopt::nlopt_cxx)
  set(NLopt_FOUND FALSE)
endif()
amtcal_require(NLopt_FOUND "NLopt (C++ interface, target NLopt::nlopt_cxx)" "libnlopt-cxx-dev")

find_package(CLI11 QUIET CONFIG)
amtcal_require(CLI11_FOUND "CLI11" "libcli11-dev")

find_package(tomlplusplus QUIET CONFIG)
amtcal_require(tomlplusplus_FOUND "toml++" "libtomlplusplus-dev")

find_package(nlohmann_json 3.11 QUIET CONFIG)
amtcal_require(nlohmann_json_FOUND "nlohmann_json >= 3.11" "nlohmann-json3-dev")

find_package(fmt QUIET CONFIG)
amtcal_require(fmt_FOUND "fmt" "libfmt-dev")

# MDF4 DZ blocks (deflate): calib/src/formats/mdf4_reader.cpp.
find_package(ZLIB QUIET)
amtcal_require(ZLIB_FOUND "zlib" "zlib1g-dev")

find_package(PkgConfig QUIET)
amtcal_require(PKG_CONFIG_FOUND "pkg-config" "pkg-config")
pkg_check_modules(LCM QUIET IMPORTED_TARGET lcm)
amtcal_require(LCM_FOUND "LCM (pkg-config lcm; needs glib)" "liblcm-dev libglib2.0-dev")
find_program(LCM_GEN_EXECUTABLE lcm-gen)
amtcal_require(LCM_GEN_EXECUTABLE "lcm-gen" "liblcm-bin")

# Distributed campaigns (mpirun -np N amtcal-calib campaign ...): Open MPI.
find_package(MPI QUIET COMPONENTS CXX)
amtcal_require(MPI_CXX_FOUND "MPI (C++ bindings, target MPI::MPI_CXX)" "openmpi-bin libopenmpi-dev")
find_program(AMTCAL_MPIEXEC NAMES mpirun mpiexec)
amtcal_require(AMTCAL_MPIEXEC "mpirun" "openmpi-bin")

find_path(LINUX_CAN_INCLUDE_DIR linux/can/raw.h)
amtcal_require(LINUX_CAN_INCLUDE_DIR "Linux CAN headers (linux/can/raw.h)" "linux-libc-dev")

if(AMTCAL_BUILD_BENCHMARKS)
  find_package(benchmark QUIET CONFIG)
  amtcal_require(benchmark_FOUND "Google Benchmark" "libbenchmark-dev")
endif()
