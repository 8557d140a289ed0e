// Strict reading of report fields: each accessor names the file and the dotted field path
// ("results[3].cracks") in the InputError it throws. Shared by the report parsers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/input_error.h"

namespace wtcheck {

class JsonFields {
 public:
  using json = nlohmann::json;
  explicit JsonFields(std::string file) : file_(std::move(file)) {}

  static std::string path(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }
  const json& field(const json& obj, const std::string& key, const std::string& where) const {
    if (!obj.is_object()) throw InputError(file_, where, "expected an object");
    const auto it = obj.find(key);
    if (it == obj.end()) throw InputError(file_, path(where, key), "missing");
    return *it;
  }
  // Counts are summed over rows and shards: at most 2^53 each by default (exact in a
  // double), so no sum wraps around. Seeds pass UINT64_MAX.
  static constexpr std::uint64_t kMaxCount = std::uint64_t(1) << 53;
  std::uint64_t count(const json& obj, const std::string& key, const std::string& where,
                      std::uint64_t max = kMaxCount) const {
    const json& v = field(obj, key, where);
    if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
      throw InputError(file_, path(where, key), "expected a non-negative integer");
    const std::uint64_t n = v.get<std::uint64_t>();
    if (n > max) throw InputError(file_, path(where, key), std::to_string(n) + " is too large (at most " + std::to_string(max) + ")");
    return n;
  }
  // A count written as null where it does not apply; 0 then.
  std::uint64_t count_or_null(const json& obj, const std::string& key, const std::string& where) const {
    return field(obj, key, where).is_null() ? 0 : count(obj, key, where);
  }
  double number(const json& obj, const std::string& key, const std::string& where) const {
    const json& v = field(obj, key, where);
    if (!v.is_number()) throw InputError(file_, path(where, key), "expected a number");
    return v.get<double>();
  }
  std::string text(const json& obj, const std::string& key, const std::string& where) const {
    const json& v = field(obj, key, where);
    if (!v.is_string()) throw InputError(file_, path(where, key), "expected a string");
    return v.get<std::string>();
  }
  bool flag(const json& obj, const std::string& key, const std::string& where) const {
    const json& v = field(obj, key, where);
    if (!v.is_boolean()) throw InputError(file_, path(where, key), "expected true or false");
    return v.get<bool>();
  }
  const json& array(const json& obj, const std::string& key, const std::string& where) const {
    const json& v = field(obj, key, where);
    if (!v.is_array()) throw InputError(file_, path(where, key), "expected an array");
    return v;
  }
  std::vector<std::string> names(const json& obj, const std::string& key, const std::string& where) const {
    std::vector<std::string> out;
    const json& a = array(obj, key, where);
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!a[i].is_string())
        throw InputError(file_, path(where, key) + "[" + std::to_string(i) + "]", "expected a string");
      out.push_back(a[i].get<std::string>());
    }
    return out;
  }
  // A whole document: an object whose "format" is `expected`.
  void expect_format(const json& doc, const char* expected) const {
    if (!doc.is_object()) throw InputError(file_, "", "expected a JSON object");
    const std::string f = text(doc, "format", "");
    if (f != expected)
      throw InputError(file_, "format", "expected \"" + std::string(expected) + "\", got " + quote_input(f));
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace wtcheck
