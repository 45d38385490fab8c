#pragma once
// A small JSON builder for summary files: objects, arrays, strings, numbers, booleans.
#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace pushsim::engine {

class JsonWriter {
 public:
  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  JsonWriter& key(std::string_view k);
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(double x);  // non-finite numbers become null
  JsonWriter& value(int x) { return value(static_cast<double>(x)); }
  JsonWriter& value(bool b);
  JsonWriter& value(const Eigen::Vector3d& v);
  JsonWriter& null();
  /// The document, newline-terminated. @pre every object and array is closed.
  std::string str() const;

 private:
  void separate();
  void appendString(std::string_view s);
  JsonWriter& close(char bracket);
  void indent();
  std::string out_;
  std::vector<bool> first_;  // per open container: nothing written yet
  bool after_key_ = false;
};

}  // namespace pushsim::engine
