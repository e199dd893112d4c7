#pragma once
// A parameter of a set that is not valid, with the key that declares it (the row of the set's table,
// e.g. "primary.spring.kx" of the vehicle set), so that a reader of the set's file can point at the
// key's file and line without guessing. Derives from std::invalid_argument, which the model's
// constructors have always thrown for bad parameters.
#include <stdexcept>
#include <string>

namespace ttdyn::parameters {

class ParameterError : public std::invalid_argument {
 public:
  // set: the set's name in messages ("vehicle"); key: the row's key; detail: what is wrong.
  ParameterError(const std::string& set, std::string key, std::string detail)
      : std::invalid_argument(set + " parameter " + key + ": " + detail),
        key_(std::move(key)),
        detail_(std::move(detail)) {}

  const std::string& key() const { return key_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string key_, detail_;
};

}  // namespace ttdyn::parameters
