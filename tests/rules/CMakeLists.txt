# Enforcement of docs/CODING_RULES.md for tcu/.

# 1. No tcu object file references the heap, exceptions or RTTI.
add_test(NAME tcu_rules_no_forbidden_symbols
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DARCHIVE=$<TARGET_FILE:amtcal_tcu>
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckTcuSymbols.cmake)
set_tests_properties(tcu_rules_no_forbidden_symbols PROPERTIES LABELS "rules;tcu")

# 2. The check itself works: a library built with the tcu flags that calls new and malloc
#    must be reported, naming the symbols.
add_library(tcu_rules_fixture_heap STATIC fixture_uses_heap.cpp)
amtcal_tcu_flags(tcu_rules_fixture_heap)
add_test(NAME tcu_rules_symbol_check_detects_heap
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DARCHIVE=$<TARGET_FILE:tcu_rules_fixture_heap>
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckTcuSymbols.cmake)
set_tests_properties(tcu_rules_symbol_check_detects_heap PROPERTIES LABELS "rules;tcu"
  PASS_REGULAR_EXPRESSION "forbidden symbol _Zn[wa][mj].*forbidden symbol malloc|forbidden symbol malloc.*forbidden symbol _Zn[wa][mj]")

# 3. At run time: zero heap allocations over 10,000 TCU steps.
amtcal_add_gtest(test_tcu_no_heap LABEL rules SOURCES test_no_heap_in_step.cpp LIBS amtcal::tcu amtcal_test_allocation_counter)
target_include_directories(test_tcu_no_heap PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
