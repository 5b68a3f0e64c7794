// Counts every heap allocation of the test binary that links allocation_counter.cpp:
// operator new/new[] always, and the C allocator (malloc, calloc, realloc) outside
// AddressSanitizer, which owns malloc itself. The harness of docs/CODING_RULES.md rule 1.
#ifndef AMTCAL_TESTS_SUPPORT_ALLOCATION_COUNTER_HPP
#define AMTCAL_TESTS_SUPPORT_ALLOCATION_COUNTER_HPP

namespace amtcal::test {

/// True when malloc & co. are counted too (false under AddressSanitizer).
bool counts_c_allocator();

/// Counts allocations between start and stop; returns the count at stop.
void start_counting_allocations();
long stop_counting_allocations();

}  // namespace amtcal::test

#endif
