# ctest: amtcal-calib campaign on 2 MPI ranks vs. one process with 2 threads.
# Inputs: CALIB (amtcal-calib), MPIRUN, CONFIG, WORK (scratch directory).
file(REMOVE_RECURSE ${WORK})
set(created --created 2026-01-01T00:00:00Z)
execute_process(COMMAND ${CALIB} campaign --config ${CONFIG} --out ${WORK}/local --threads 2 ${created}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "one-process campaign failed (${rc}):\n${out}\n${err}")
endif()
# Loopback only (docs: ../shared/ECOSYSTEM.md "Distributed runs"); root needs --allow-run-as-root.
execute_process(COMMAND ${MPIRUN} --allow-run-as-root --oversubscribe -np 2 --mca btl self,vader
                        --mca oob_tcp_if_include lo
                        ${CALIB} campaign --config ${CONFIG} --out ${WORK}/mpi --threads 1 ${created}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "MPI campaign failed (${rc}):\n${out}\n${err}")
endif()
if(NOT out MATCHES "MPI, 2 ranks x 1 thread")
  message(FATAL_ERROR "the MPI run did not run on 2 ranks:\n${out}")
endif()
file(GLOB_RECURSE files RELATIVE ${WORK}/local ${WORK}/local/maps/* ${WORK}/local/fronts/* ${WORK}/local/maps.dcm)
list(LENGTH files n)
if(n LESS 8)
  message(FATAL_ERROR "expected 3 maps, 4 fronts and the DCM, found: ${files}")
endif()
foreach(f IN LISTS files)
  file(READ ${WORK}/local/${f} a HEX)
  if(NOT EXISTS ${WORK}/mpi/${f})
    message(FATAL_ERROR "${f} missing in the MPI run")
  endif()
  file(READ ${WORK}/mpi/${f} b HEX)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "${f} differs between the MPI and the one-process run")
  endif()
endforeach()
message(STATUS "campaign_mpi: ${n} files identical: ${files}")
