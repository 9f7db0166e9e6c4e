// The one exception type for bad input (config files, --set overrides, command-line values).
// Its message already names the place (file:line:column or the --set text), the key and what
// was expected, so callers print what() as is and exit with status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace fdcmac {

class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace fdcmac
