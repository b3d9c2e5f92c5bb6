// A small JSON reader for world files: keeps the line of every value so that the world checker
// can name the line of a bad field. Malformed input gives an error (line, column, reason), never
// a crash: nesting is limited and every read is bounds-checked.
#ifndef AIBO_HOST_SIM_JSON_H
#define AIBO_HOST_SIM_JSON_H

#include <string>
#include <utility>
#include <vector>

namespace aibo::sim::json {

enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };

struct Value {
  Type type = Type::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<Value> items;                           // array
  std::vector<std::pair<std::string, Value>> fields;  // object, in file order
  int line = 0;

  const Value* find(const std::string& key) const;
};

struct Error {
  int line = 0;
  int column = 0;
  std::string message;
};

// Nesting deeper than this is rejected: world files are about 5 levels deep, and the limit keeps
// a hostile file from exhausting the stack.
inline constexpr int kMaxDepth = 64;

bool parse(const std::string& text, Value* out, Error* err);

}  // namespace aibo::sim::json

#endif
