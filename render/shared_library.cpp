#include "render/shared_library.hpp"

#include <dlfcn.h>

namespace sievelab {

void* open_shared_library(std::initializer_list<const char*> names, std::string* error) {
  std::string reasons;
  for (const char* name : names) {
    if (void* library = ::dlopen(name, RTLD_NOW | RTLD_LOCAL)) return library;
    const char* why = ::dlerror();
    reasons += (reasons.empty() ? "" : "; ") + std::string(why ? why : name);
  }
  if (error) *error = reasons;
  return nullptr;
}

void* shared_library_symbol(void* library, const char* name) { return library ? ::dlsym(library, name) : nullptr; }

}  // namespace sievelab
