// Opens tests/sanitizer/dtls_module.cpp's library (argv[1]), touches its thread-local block on
// the main thread and on a second one, and exits: under ASan with leak checking, the exit's
// leak check must finish (exit status 0). Returns 3 when the block is not at page offset 16
// (run with ASAN_OPTIONS=max_redzone=16), so that the check cannot pass without the case.
#include <dlfcn.h>

#include <cstdint>
#include <cstdio>
#include <thread>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  void* library = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
  if (!library) {
    std::fprintf(stderr, "dtls_check: %s\n", dlerror());
    return 2;
  }
  using Touch = char* (*)();
  const auto touch = reinterpret_cast<Touch>(dlsym(library, "touch_block"));
  if (!touch) return 2;
  const auto offset = reinterpret_cast<std::uintptr_t>(touch()) % 4096;
  std::printf("dynamic TLS block at page offset %ju\n", static_cast<std::uintmax_t>(offset));
  std::thread([touch] { touch()[1] = 2; }).join();
  return offset == 16 ? 0 : 3;
}
