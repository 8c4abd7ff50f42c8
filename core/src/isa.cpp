#include "covnav/core/isa.h"

#include <cstdlib>

#include "covnav/core/error.h"

namespace covnav::core {

namespace {

Isa detectIsa() {
  const char* env = std::getenv("COVNAV_ISA");
  const std::string value = env ? env : "";
  Isa isa;
  if (value.empty() || value == "auto") {
    if (isaSupported(Isa::kAvx512)) return Isa::kAvx512;
    return isaSupported(Isa::kAvx2) ? Isa::kAvx2 : Isa::kSse2;
  } else if (value == "sse2") {
    isa = Isa::kSse2;
  } else if (value == "avx2") {
    isa = Isa::kAvx2;
  } else if (value == "avx512") {
    isa = Isa::kAvx512;
  } else {
    throw Error("COVNAV_ISA='" + value + "': expected sse2, avx2, avx512 or auto");
  }
  if (!isaSupported(isa)) {
    throw Error("COVNAV_ISA='" + value + "': this CPU does not support it (unset COVNAV_ISA)");
  }
  return isa;
}

}  // namespace

const char* isaName(Isa isa) {
  switch (isa) {
    case Isa::kSse2:
      return "sse2";
    case Isa::kAvx2:
      return "avx2";
    case Isa::kAvx512:
      return "avx512";
    case Isa::kAuto:
      break;
  }
  return "auto";
}

bool isaSupported(Isa isa) {
#if defined(__x86_64__) || defined(__i386__)
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (isa == Isa::kAvx2) return avx2;
  // libgcc's __builtin_cpu_supports reports AVX-512 only where the OS saves its registers (XCR0).
  if (isa == Isa::kAvx512) {
    return avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
  }
  return true;
#else
  return isa == Isa::kAuto;
#endif
}

std::vector<Isa> supportedIsas() {
  std::vector<Isa> out;
  for (Isa isa : {Isa::kSse2, Isa::kAvx2, Isa::kAvx512}) {
    if (isaSupported(isa)) out.push_back(isa);
  }
  return out;
}

Isa activeIsa() {
  static const Isa isa = detectIsa();
  return isa;
}

Isa resolveIsa(Isa isa) {
  if (isa == Isa::kAuto) return activeIsa();
  if (!isaSupported(isa)) {
    throw Error(std::string("instruction set ") + isaName(isa) +
                " requested, but this CPU lacks it");
  }
  return isa;
}

}  // namespace covnav::core
