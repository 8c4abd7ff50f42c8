#include "cli_common.h"

#include "covnav/core/error.h"
#include "covnav/prediction/folders.h"
#include "covnav/prediction/predictor_errors.h"
#include "covnav/prediction/predictor_registry.h"

namespace covnav::apps {

std::string dataRootFromFlag(const std::string& data_flag) {
  try {
    return covnav::prediction::resolveDataRoot(data_flag);
  } catch (const Error& e) {
    throw Error(std::string(e.what()) + " (pass --data DIR)");
  }
}

void requireRegisteredPredictor(const std::string& name) {
  try {
    (void)covnav::prediction::PredictorRegistry::instance().entry(name);
  } catch (const covnav::prediction::UnknownPredictorError& e) {
    throw UsageError(e.what());  // a bad flag value: exit 2 like a parse error
  }
}

void recordCommandLine(CLI::App* cmd, const std::string& prefix, std::shared_ptr<std::string> out) {
  cmd->parse_complete_callback([cmd, prefix, out] {
    std::string s = prefix;
    for (const auto& r : cmd->get_options()) {
      for (const auto& v : r->results()) {
        s += " " + (r->get_name().rfind("--", 0) == 0 ? r->get_name() + " " : std::string()) + v;
      }
    }
    *out = s;
  });
}

}  // namespace covnav::apps
