#include "cli_common.h"

#include <cstdio>
#include <cstdlib>

#include "covnav/core/atomic_file.h"
#include "covnav/core/closest_name.h"
#include "covnav/core/error.h"
#include "covnav/core/number_text.h"
#include "covnav/prediction/folders.h"
#include "covnav/prediction/predictor_errors.h"
#include "covnav/prediction/predictor_registry.h"

namespace covnav::apps {

CLI::Option* addDataFlag(CLI::App* app, std::string* value) {
  return app->add_option("--data", *value,
                         "ETH/UCY data folder (default: $COVNAV_DATA, else "
                         "../shared/data/eth_ucy beside the repository)");
}

CLI::Option* addModelsFlag(CLI::App* app, std::string* value, const std::string& use) {
  return app->add_option("--models", *value,
                         "trained models folder, " + use +
                             " (default: $COVNAV_MODELS, the installed share/covnav/models, or "
                             "the repository's models/)");
}

CLI::Option* addOutFlag(CLI::App* app, std::string* value, const std::string& what) {
  return app->add_option("--out", *value, what);
}

CLI::Option* addJsonFlag(CLI::App* app, std::string* value, const std::string& what) {
  return app->add_option("--json", *value, what);
}

std::string dataRootFromFlag(const std::string& data_flag) {
  try {
    return covnav::prediction::resolveDataRoot(data_flag);
  } catch (const Error& e) {
    throw Error(std::string(e.what()) + " (pass --data DIR)");
  }
}

std::string replayDataRootFromFlag(const std::string& data_flag, const std::string& scenario_file,
                                   const std::string& replayed_file) {
  try {
    return dataRootFromFlag(data_flag);
  } catch (const Error& e) {
    throw Error("scenario " + scenario_file + " replays " + replayed_file + ": " + e.what());
  }
}

void requireRegisteredPredictor(const std::string& name) {
  try {
    (void)covnav::prediction::PredictorRegistry::instance().entry(name);
  } catch (const covnav::prediction::UnknownPredictorError& e) {
    throw UsageError(e.what());  // a bad flag value: exit 2 like a parse error
  }
}

CLI::Validator integerIn(std::int64_t lo, std::int64_t hi) {
  const std::string range = "[" + core::formatBound(static_cast<double>(lo)) + ", " +
                            core::formatBound(static_cast<double>(hi)) + "]";
  return CLI::Validator(
      [lo, hi](std::string& text) {
        std::int64_t v = 0;
        const std::string problem = core::parseInteger(text, lo, hi, &v);
        if (problem.empty()) text = std::to_string(v);
        return problem;
      },
      "in " + range);
}

CLI::Validator numberIn(double lo, double hi, bool open) {
  const std::string range = (open ? "(" : "[") + core::formatBound(lo) + ", " +
                            core::formatBound(hi) + (open ? ")" : "]");
  return CLI::Validator(
      [lo, hi, open, range](std::string& text) {
        double v = 0.0;
        std::string problem = core::parseFiniteNumber(text, &v);
        const bool inside = open ? (v > lo && v < hi) : (v >= lo && v <= hi);
        if (problem.empty() && !inside)
          problem = core::quoteToken(text) + " is out of range " + range;
        if (problem.empty()) {  // the shortest text that reads back as v
          char buf[40];
          for (int digits = 15; digits <= 17; ++digits) {
            std::snprintf(buf, sizeof buf, "%.*g", digits, v);
            if (std::strtod(buf, nullptr) == v) break;
          }
          text = buf;
        }
        return problem;
      },
      "in " + range);
}

CLI::Validator seedRange() { return integerIn(0, kSeedMax); }

CLI::Validator deltaRange() { return numberIn(0.0, 1.0, true); }

void requireWritableFile(const std::string& flag, const std::string& path) {
  if (path.empty()) return;
  if (const auto problem = core::outputFileProblem(path); !problem.empty())
    throw UsageError(flag + ": " + problem);
}

void requireWritableFolder(const std::string& flag, const std::string& path) {
  if (path.empty()) return;
  if (const auto problem = core::outputFolderProblem(path); !problem.empty())
    throw UsageError(flag + ": " + problem);
}

void requireCombination(const CLI::Option* option, bool needed_is_set, const std::string& needed) {
  if (option->count() > 0 && !needed_is_set)
    throw UsageError(option->get_name() + " has no effect without " + needed);
}

std::string unknownSubcommandMessage(const CLI::App& root, int argc, const char* const* argv) {
  const CLI::App* app = &root;
  std::string path = "covnav";
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    const auto subs = app->get_subcommands([](const CLI::App*) { return true; });
    if (subs.empty() || word.empty() || word[0] == '-') return {};
    const CLI::App* next = nullptr;
    std::vector<std::string> names;
    for (const CLI::App* s : subs) {
      if (s->get_name().empty()) continue;  // option groups
      names.push_back(s->get_name());
      if (s->get_name() == word) next = s;
    }
    if (!next) {
      const std::string nearest = core::closestName(word, names);
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      return path + ": unknown command " + core::quoteToken(word) +
             (nearest.empty() ? "" : "; did you mean '" + nearest + "'?") + " (commands: " + known +
             ")";
    }
    app = next;
    path += " " + word;
  }
  return {};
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
