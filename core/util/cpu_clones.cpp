#include "core/util/cpu_clones.hpp"

namespace sievelab {

const char* cpu_clone_in_use() {
#ifdef SIEVELAB_USE_CPU_CLONES
  // the order of the resolver's choice: the widest the CPU supports
  __builtin_cpu_init();
  if (__builtin_cpu_supports("x86-64-v4")) return "x86-64-v4";
  if (__builtin_cpu_supports("x86-64-v3")) return "x86-64-v3";
  return "x86-64";
#elif defined(SIEVELAB_ARCH_NAME)
  return "built for -march=" SIEVELAB_ARCH_NAME;
#else
  return "single path";
#endif
}

}  // namespace sievelab
