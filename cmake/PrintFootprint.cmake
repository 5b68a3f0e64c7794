# cmake -DSIZE_TOOL=<size> -DNM=<nm> -DELF=file.elf -P PrintFootprint.cmake
# Prints flash (text + data) and RAM (data + bss) of the bare-metal image and fails the build
# when it exceeds the budget (64 KiB flash, 16 KiB RAM, SPEC §9) or links an allocator.
set(_flash_budget 65536)
set(_ram_budget 16384)
execute_process(COMMAND ${SIZE_TOOL} -B ${ELF} OUTPUT_VARIABLE _out RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "${SIZE_TOOL} failed on ${ELF}")
endif()
string(REGEX MATCH "\n[ \t]*([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)" _m "${_out}")
math(EXPR _flash "${CMAKE_MATCH_1} + ${CMAKE_MATCH_2}")
math(EXPR _ram "${CMAKE_MATCH_2} + ${CMAKE_MATCH_3}")
message("${_out}")
message("amtcal tcu footprint (cortex-m7): flash ${_flash} bytes (text+data), RAM ${_ram} bytes (data+bss, without stack); budget ${_flash_budget} / ${_ram_budget}")
if(_flash GREATER _flash_budget OR _ram GREATER _ram_budget)
  message(FATAL_ERROR "amtcal tcu footprint over budget")
endif()
# A linked allocator means something in the image calls it (newlib's malloc is _malloc_r).
execute_process(COMMAND ${NM} ${ELF} OUTPUT_VARIABLE _syms RESULT_VARIABLE _rc)
if(_syms MATCHES "[ \t](malloc|_malloc_r|__cxa_throw)\n")
  message(FATAL_ERROR "amtcal tcu footprint image links ${CMAKE_MATCH_1}: heap or exceptions on target (docs/CODING_RULES.md)")
endif()
