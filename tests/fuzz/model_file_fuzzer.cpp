// libFuzzer target: the checks that fence libtorch when covnav reads a network file (.pt): the
// archive structure before torch::load (detail::checkModelArchive) and the metadata after it
// (detail::checkModelMeta). libtorch and nlohmann are not instrumented, so these covnav-owned
// checks are what the fuzzer tests. The first byte picks the check; refusals are covnav::Error.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "covnav/core/error.h"
#include "model_file_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace covnav::prediction::detail;
  if (size == 0) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (data[0] & 1) {
      checkModelArchive("fuzz.pt", bytes);
    } else {
      // The metadata as libtorch hands it over: a string; checked for the models covnav reads.
      static const char* const kModels[] = {"covnet", "goal", "social_lstm", "trajectron"};
      const auto meta = checkModelMeta("fuzz.pt", std::string(bytes), kModels[(data[0] >> 1) % 4],
                                       (data[0] & 8) ? "eth" : "");
      if (!meta.is_object()) std::abort();
    }
  } catch (const covnav::Error&) {
    // refused: the expected outcome for most inputs
  }
  return 0;
}
