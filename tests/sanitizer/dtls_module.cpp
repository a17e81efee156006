// A library opened with dlopen whose thread-local block (4,000 bytes: ASan's 4,096-byte size
// class, page-aligned chunks) the runtime places 16 bytes past a page boundary when the
// redzone is 16 bytes: the layout that the __tls_get_addr interceptor misreads
// (cmake/asan_default_options.cpp).
thread_local char block[4000];

extern "C" __attribute__((visibility("default"))) char* touch_block() {
  block[0] = 1;
  return block;
}
