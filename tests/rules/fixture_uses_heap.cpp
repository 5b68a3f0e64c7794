// Deliberately breaks docs/CODING_RULES.md: the symbol check must report this library.
// Built with the tcu flags, never linked into anything.
#include <cstdlib>

int* fixture_make_int() { return new int(42); }
void* fixture_grab_bytes() { return std::malloc(16U); }
