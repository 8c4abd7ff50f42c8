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
    return isaSupported(Isa::kAvx2) ? Isa::kAvx2 : Isa::kSse2;
  } else if (value == "sse2") {
    isa = Isa::kSse2;
  } else if (value == "avx2") {
    isa = Isa::kAvx2;
  } else {
    throw Error("COVNAV_ISA='" + value + "': expected sse2, avx2 or auto");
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
    case Isa::kAuto:
      break;
  }
  return "auto";
}

bool isaSupported(Isa isa) {
#if defined(__x86_64__) || defined(__i386__)
  if (isa == Isa::kAvx2) return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return true;
#else
  return isa == Isa::kAuto;
#endif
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
