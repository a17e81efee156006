// The AddressSanitizer runtime's defaults for every program of a SIEVELAB_SANITIZE=address build
// (CMakeLists.txt links this file into each); ASAN_OPTIONS, read after them, can still set any
// flag.
//
// intercept_tls_get_addr=0: up to LLVM 16 and GCC 13 (Debian 12 has clang 16 and GCC 12) the
// runtime's __tls_get_addr interceptor takes a dynamic TLS block that starts 16 bytes past a
// page boundary for one with glibc 2.19's header, and records as its range the two words
// before it; since glibc 2.25 there is no such header, so a block that lands there by chance
// gives LeakSanitizer's tracer a garbage range to scan, and the process dies at exit ("Tracer
// caught signal 11", google/sanitizers#1322). The renderer opens the GL stack with dlopen, whose
// thread-locals are such blocks, so which run crashed depended on the heap's layout.
// Without the interceptor leaks are still found (stacks, static TLS, globals and the heap are
// scanned); dynamic TLS blocks are not scanned for roots, and only the dlopen'ed GL stack has
// them (its allocations are suppressed in .ci/lsan.supp). tests/sanitizer checks the case.
extern "C" __attribute__((visibility("default"), used)) const char* __asan_default_options() {
  return "intercept_tls_get_addr=0";
}
