// Reading JSON with errors that name the file and the key path: every JSON reader
// (model, scene, benchmark matrix, eval points, generator parameters) takes its values
// through JsonField, so a value of the wrong type reads
// `scenes/x.json: views.closeup.fov_y_deg: expected a number, got a string`
// instead of the parser's own text. Templated on the document type (nlohmann::json or
// nlohmann::ordered_json).
#pragma once

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "model/error.h"

namespace igacast {

// "a number", "a string", ...: what a JSON value is, for messages.
template <class J>
std::string jsonKind(const J& j) {
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_boolean()) return "a boolean";
  if (j.is_array()) return "an array";
  if (j.is_object()) return "an object";
  return "null";
}

// A JSON value with where it is: the file, the patch (-1: none) and the key path. The
// file name must outlive the field (readers keep it as their path argument).
template <class J>
class JsonField {
 public:
  JsonField(const J& j, const std::string& file, std::string key = "", int patch = -1)
      : j_(&j), file_(&file), key_(std::move(key)), patch_(patch) {}

  const J& json() const { return *j_; }
  const std::string& key() const { return key_; }
  const std::string& file() const { return *file_; }

  [[noreturn]] void fail(const std::string& message) const {
    throw ModelError(*file_, patch_, key_.empty() ? "(top level)" : key_, message);
  }

  // The same value as the top of patch p's keys ("patch 3: degrees[0]").
  JsonField patch(int p) const { return JsonField(*j_, *file_, "", p); }

  bool has(const std::string& name) const { return j_->is_object() && j_->contains(name); }

  // A member that must be there.
  JsonField at(const std::string& name) const {
    object();
    const auto it = j_->find(name);
    if (it == j_->end()) JsonField(*j_, *file_, child(name), patch_).fail("missing");
    return JsonField(*it, *file_, child(name), patch_);
  }
  JsonField at(size_t i) const {
    array();
    if (i >= j_->size()) fail(fmt::format("has {} elements, no [{}]", j_->size(), i));
    return JsonField((*j_)[i], *file_, fmt::format("{}[{}]", key_, i), patch_);
  }

  const J& object() const {
    if (!j_->is_object()) expected("an object");
    return *j_;
  }
  const J& array() const {
    if (!j_->is_array()) expected("an array");
    return *j_;
  }
  size_t size() const { return array().size(); }
  // An array of exactly n elements.
  const J& array(size_t n) const {
    if (size() != n) fail(fmt::format("expected {} elements, got {}", n, j_->size()));
    return *j_;
  }

  double number() const {
    if (!j_->is_number()) expected("a number");
    return j_->template get<double>();
  }
  // An integral number in [lo, hi] (2.0 counts as 2).
  int integer(long lo = -2147483647L, long hi = 2147483647L) const {
    const bool integral =
        j_->is_number_integer() ||
        (j_->is_number() && std::floor(j_->template get<double>()) == j_->template get<double>());
    if (!integral)
      fail(
          fmt::format("expected an integer, got {}", j_->is_number() ? j_->dump() : jsonKind(*j_)));
    const double v = j_->template get<double>();
    if (!(v >= double(lo) && v <= double(hi)))
      fail(fmt::format("{} is not in [{}, {}]", j_->dump(), lo, hi));
    return static_cast<int>(v);
  }
  std::string string() const {
    if (!j_->is_string()) expected("a string");
    return j_->template get<std::string>();
  }
  bool boolean() const {
    if (!j_->is_boolean()) expected("true or false");
    return j_->template get<bool>();
  }

  // Optional members: the default when absent, else a value of the right type.
  double number(const std::string& name, double def) const {
    return has(name) ? at(name).number() : def;
  }
  int integer(const std::string& name, int def, long lo = -2147483647L,
              long hi = 2147483647L) const {
    return has(name) ? at(name).integer(lo, hi) : def;
  }
  std::string string(const std::string& name, const std::string& def) const {
    return has(name) ? at(name).string() : def;
  }
  bool boolean(const std::string& name, bool def) const {
    return has(name) ? at(name).boolean() : def;
  }

  // An object's members in the document's order.
  std::vector<std::pair<std::string, JsonField>> members() const {
    std::vector<std::pair<std::string, JsonField>> out;
    for (auto it = object().begin(); it != j_->end(); ++it)
      out.emplace_back(it.key(), JsonField(it.value(), *file_, child(it.key()), patch_));
    return out;
  }

 private:
  std::string child(const std::string& name) const {
    return key_.empty() ? name : key_ + "." + name;
  }
  [[noreturn]] void expected(const char* what) const {
    fail(fmt::format("expected {}, got {}", what, jsonKind(*j_)));
  }

  const J* j_;
  const std::string* file_;
  std::string key_;
  int patch_;
};

// Parses a whole document; a syntax error names the file and the parser's position.
template <class J = nlohmann::json>
J parseJsonFile(const std::string& content, const std::string& file) {
  try {
    return J::parse(content);
  } catch (const nlohmann::json::exception& e) {  // parse_error, out_of_range (1e400)
    throw ModelError(file, -1, "json", e.what());
  }
}

}  // namespace igacast
