#pragma once

#include <string>
#include <vector>

#include "covnav/core/error.h"

namespace covnav::prediction {

/// Thrown by PredictorRegistry::entry() and create() (and so makePredictor()) for a name the
/// registry does not know; the message lists the known names. A caller that maps errors to
/// exit codes (the CLI: a bad flag value) catches this type instead of reading the message.
class UnknownPredictorError final : public Error {
 public:
  UnknownPredictorError(std::string name, std::vector<std::string> known);
  const std::string& name() const { return name_; }                 ///< the unknown name
  const std::vector<std::string>& known() const { return known_; }  ///< registered names

 private:
  std::string name_;
  std::vector<std::string> known_;
};

}  // namespace covnav::prediction
