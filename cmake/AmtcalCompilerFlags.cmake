# Compiler flags, one place for all of them.
#
# amtcal_tcu_flags(target): the rules of docs/CODING_RULES.md that a compiler can enforce.
# No exceptions, no RTTI, no thread-safe statics (no hidden locks), and a strict warning set
# treated as errors, so an implicit conversion or a double promotion breaks the build.
set(AMTCAL_TCU_WARNINGS
    -Wall -Wextra -Wpedantic -Werror
    -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion
    -Wold-style-cast -Wcast-qual -Wcast-align -Wundef -Wfloat-conversion
    -Wnull-dereference -Wswitch-enum -Wimplicit-fallthrough -Wvla
    -Wnon-virtual-dtor -Woverloaded-virtual -Wredundant-decls)
set(AMTCAL_TCU_CODEGEN -fno-exceptions -fno-rtti -fno-threadsafe-statics)

function(amtcal_tcu_flags target)
  target_compile_options(${target} PRIVATE ${AMTCAL_TCU_WARNINGS} ${AMTCAL_TCU_CODEGEN})
  # GCC also supports -Wuseless-cast and -Wduplicated-cond; clang (clang-tidy) does not.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wuseless-cast -Wduplicated-cond -Wduplicated-branches -Wlogical-op)
  endif()
endfunction()

# amtcal_host_flags(target): plant/, calib/, bus/ and tests. Modern C++, warnings as errors,
# exceptions allowed (they are turned into error values at the library boundaries).
function(amtcal_host_flags target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror -Wshadow -Wnon-virtual-dtor)
endfunction()
