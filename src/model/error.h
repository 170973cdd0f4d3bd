// The one error type for bad input: it names the file, the patch and the field.
#pragma once

#include <stdexcept>
#include <string>

namespace igacast {

class ModelError : public std::runtime_error {
 public:
  // patch < 0: the error is not about one patch.
  ModelError(std::string file, int patch, std::string field, const std::string& message);

  const std::string& file() const { return file_; }
  int patch() const { return patch_; }
  const std::string& field() const { return field_; }
  // The text after the file, patch and field.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int patch_;
  std::string field_;
  std::string message_;
};

}  // namespace igacast
