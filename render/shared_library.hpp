// The off-screen GL libraries (libEGL, libOSMesa and, behind them, Mesa's llvmpipe with
// libLLVM) opened when the first context is made, not at program start: linked directly
// they are mapped and relocated by every command, also those that never draw (`check`, a run
// without pictures), which costs about 55 MB of resident memory before main() runs.
#pragma once
#include <initializer_list>
#include <string>

namespace sievelab {

// dlopen of the first of `names` that loads (RTLD_NOW | RTLD_LOCAL); nullptr with every
// loader message in *error. A library once opened stays open for the life of the process: a
// GL driver cannot be unloaded safely (Mesa and LLVM register process-wide state).
void* open_shared_library(std::initializer_list<const char*> names, std::string* error);

// The address of `name` in `library` as a function pointer of type F; nullptr when missing.
void* shared_library_symbol(void* library, const char* name);
template <class F>
F library_function(void* library, const char* name) {
  return reinterpret_cast<F>(shared_library_symbol(library, name));
}

}  // namespace sievelab
