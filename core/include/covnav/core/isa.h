#pragma once

#include <string>
#include <vector>

namespace covnav::core {

/// The x86-64 instruction sets covnav's own vectorised kernels are built for (collision batch risk,
/// prediction network kernels). Each kernel set lives in one translation unit per instruction set,
/// compiled with that unit's flags only; the set is chosen once at run time, so one binary runs on
/// every x86-64 CPU.
enum class Isa {
  kAuto,  ///< the process default: activeIsa()
  kSse2,  ///< the x86-64 baseline, 2 doubles per vector
  kAvx2,  ///< AVX2 + FMA, 4 doubles per vector
  /// AVX-512 (F and DQ) with FMA, 8 doubles per vector. Where a kernel set has no unit of its own
  /// for it, that set runs its AVX2 unit (every AVX-512 CPU has AVX2 + FMA).
  kAvx512,
};

/// "auto", "sse2", "avx2" or "avx512".
const char* isaName(Isa isa);

/// True when this CPU can run kernels built for `isa` (kAuto: always).
bool isaSupported(Isa isa);

/// Every instruction set this CPU can run, narrowest first (kSse2 always, then kAvx2 and
/// kAvx512 where supported): what tests and benches loop over.
std::vector<Isa> supportedIsas();

/// The instruction set the kernels use when asked for kAuto, chosen once per process: the value of
/// the environment variable COVNAV_ISA (sse2, avx2, avx512 or auto) when set and not empty, else
/// the widest the CPU supports (__builtin_cpu_supports). Throws covnav::Error when COVNAV_ISA names
/// an unknown instruction set or one this CPU lacks (the call after that throws again).
Isa activeIsa();

/// `isa` itself, or activeIsa() for kAuto; throws covnav::Error when this CPU cannot run it.
Isa resolveIsa(Isa isa);

}  // namespace covnav::core
