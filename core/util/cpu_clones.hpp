// SIEVELAB_CPU_CLONES: the step's hot loops built three times, for AVX-512 (x86-64-v4), AVX2
// (x86-64-v3) and the portable baseline, with one of them picked when the program loads, by
// the CPU it runs on (GCC's target_clones, an ifunc). The portable build (no -march) then gets
// the wide vectors where the machine has them: 9 % on the floor bench, 10 % on the woven one,
// on the project's Zen 5 (bench/README.md).
//
// The results are the same bits on every path: the build has -ffp-contract=off (no fused
// multiply-add) and no reassociation, so the wider code does the same IEEE operations in the
// same order, and libm picks its own code path at run time whatever the flags. Checked on the
// four meshes and 1 and 2 threads against the build without clones (bench/README.md).
//
// CMakeLists.txt decides (SIEVELAB_USE_CPU_CLONES): only GCC on x86-64 (clang 14 refuses
// target_clones beside flatten) and not in sanitizer builds; elsewhere, with
// -DSIEVELAB_CPU_CLONES=OFF or with SIEVELAB_ARCH set, the macro is empty.
#pragma once

#ifdef SIEVELAB_USE_CPU_CLONES
#define SIEVELAB_CPU_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SIEVELAB_CPU_CLONES
#endif

// SIEVELAB_FLATTEN: everything a hot loop calls inlined into it (GCC's flatten). Sanitizer
// builds leave it out (CMakeLists.txt defines SIEVELAB_NO_FLATTEN): they check what the code
// does, not how it is inlined, and with it GCC took 323 s to compile step.cpp under
// ASan+UBSan, the long pole of CI.
#ifdef SIEVELAB_NO_FLATTEN
#define SIEVELAB_FLATTEN
#else
#define SIEVELAB_FLATTEN [[gnu::flatten]]
#endif

namespace sievelab {

// Which of the clones this process runs: "x86-64-v4", "x86-64-v3", "x86-64" (the portable
// code), or "built for -march=..." / "single path" when the build has no clones.
const char* cpu_clone_in_use();

}  // namespace sievelab
