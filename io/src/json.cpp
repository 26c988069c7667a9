// Strict JSON parsing with nlohmann's SAX tokenizer into a tree that keeps number text.
#include "ics/io/json.hpp"

#include <sys/stat.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ics/io/error.hpp"

namespace ics::io {
namespace {

class TreeBuilder : public nlohmann::json_sax<nlohmann::json> {
 public:
  explicit TreeBuilder(const JsonLimits& limits) : limits_(limits) {}

  JsonValue root;

  bool null() override { return put(JsonValue{}); }
  bool boolean(bool v) override {
    JsonValue j;
    j.type = JsonValue::Type::Bool;
    j.boolean = v;
    return put(std::move(j));
  }
  bool number_integer(number_integer_t v) override { return number(std::to_string(v)); }
  bool number_unsigned(number_unsigned_t v) override { return number(std::to_string(v)); }
  bool number_float(number_float_t, const string_t& s) override { return number(s); }
  bool string(string_t& s) override {
    JsonValue j;
    j.type = JsonValue::Type::String;
    j.text = s;
    return put(std::move(j));
  }
  bool binary(binary_t&) override { throw InputError("", "binary values are not JSON"); }
  bool start_object(std::size_t) override { return open(JsonValue::Type::Object); }
  bool key(string_t& k) override {
    JsonValue& obj = *stack_.back();
    for (const auto& m : obj.members)
      if (m.first == k) throw InputError(path() + k, "duplicate key");
    pending_key_ = k;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(JsonValue::Type::Array); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t pos, const std::string&, const nlohmann::detail::exception& ex) override {
    std::string what = ex.what();
    const size_t colon = what.find("error");
    if (colon != std::string::npos) what = what.substr(colon);
    throw InputError("", "not valid JSON at byte " + std::to_string(pos) + ": " + what);
  }

 private:
  bool number(const std::string& s) {
    if (s.size() > limits_.max_number_chars)
      throw InputError(path(), "number has " + std::to_string(s.size()) + " characters (limit " +
                                   std::to_string(limits_.max_number_chars) + ")");
    JsonValue j;
    j.type = JsonValue::Type::Number;
    j.text = s;
    return put(std::move(j));
  }
  bool open(JsonValue::Type t) {
    if (static_cast<int>(stack_.size()) >= limits_.max_depth)
      throw InputError("", "JSON nested deeper than " + std::to_string(limits_.max_depth) + " levels");
    JsonValue j;
    j.type = t;
    JsonValue* slot = insert(std::move(j));
    stack_.push_back(slot);
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }
  bool put(JsonValue j) {
    insert(std::move(j));
    return true;
  }
  JsonValue* insert(JsonValue j) {
    if (stack_.empty()) {
      root = std::move(j);
      return &root;
    }
    JsonValue& parent = *stack_.back();
    if (parent.type == JsonValue::Type::Array) {
      parent.items.push_back(std::move(j));
      return &parent.items.back();
    }
    parent.members.emplace_back(pending_key_, std::move(j));
    return &parent.members.back().second;
  }
  std::string path() const { return ""; }

  JsonLimits limits_;
  std::vector<JsonValue*> stack_;
  std::string pending_key_;
};

}  // namespace

const JsonValue* JsonValue::find(const std::string& key) const {
  for (const auto& m : members)
    if (m.first == key) return &m.second;
  return nullptr;
}

const char* JsonValue::type_name(Type t) {
  switch (t) {
    case Type::Null: return "null";
    case Type::Bool: return "a boolean";
    case Type::Number: return "a number";
    case Type::String: return "a string";
    case Type::Array: return "an array";
    case Type::Object: return "an object";
  }
  return "?";
}

JsonValue parse_json(const std::string& text, const JsonLimits& limits) {
  if (text.size() > limits.max_bytes)
    throw InputError("", "file is larger than " + std::to_string(limits.max_bytes) + " bytes");
  TreeBuilder builder(limits);
  // Pointers into parents stay valid: a child is complete before its next sibling is added,
  // and the stack only refers to the last element of each open container.
  nlohmann::json::sax_parse(text, &builder, nlohmann::json::input_format_t::json, true);
  return std::move(builder.root);
}

std::string read_file(const std::string& path, size_t max_bytes) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw InputError("", "cannot read '" + path + "': no such file");
  if (S_ISDIR(st.st_mode)) throw InputError("", "'" + path + "' is a directory, not a file");
  if (static_cast<size_t>(st.st_size) > max_bytes)
    throw InputError("", "'" + path + "' is larger than " + std::to_string(max_bytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("", "cannot open '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  if (s.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError("", "'" + path + "' is empty");
  return s;
}

}  // namespace ics::io
