#pragma once
// The one exception type for bad input: a case file or a --set override that
// cannot be used. The app maps it to exit code 2, so its message must say
// everything a user needs: the file, the dotted key and the offending value.
#include <stdexcept>
#include <string>

namespace mps {

class CaseError : public std::runtime_error {
 public:
  explicit CaseError(const std::string& message, std::string key = {})
      : std::runtime_error(message), key_(std::move(key)) {}

  /// Dotted key the error is about ("" when it is about the file as a whole).
  const std::string& key() const noexcept { return key_; }

 private:
  std::string key_;
};

}  // namespace mps
