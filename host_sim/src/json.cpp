#include "host_sim/json.h"

#include <cstdlib>

namespace aibo::sim::json {
namespace {

class Parser {
 public:
  Parser(const std::string& t, Error* e) : text_(t), err_(e) {}

  bool parse_document(Value* out) {
    skip_ws();
    if (!parse_value(out, 0)) return false;
    skip_ws();
    if (pos_ != text_.size()) return fail("unexpected text after the JSON value");
    return true;
  }

 private:
  bool fail(const std::string& msg) {
    if (err_ != nullptr) {
      err_->line = line_;
      err_->column = static_cast<int>(pos_ - line_start_) + 1;
      err_->message = msg;
    }
    return false;
  }
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }
  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      line_start_ = pos_ + 1;
    }
    ++pos_;
  }
  void skip_ws() {
    while (!at_end()) {
      const char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        advance();
      } else {
        break;
      }
    }
  }
  bool literal(const char* word) {
    for (const char* p = word; *p != '\0'; ++p) {
      if (at_end() || text_[pos_] != *p) return fail(std::string("invalid literal, expected '") + word + "'");
      advance();
    }
    return true;
  }

  bool parse_value(Value* v, int depth) {
    if (depth > kMaxDepth) return fail("nesting too deep");
    v->line = line_;
    if (at_end()) return fail("unexpected end of file");
    const char c = peek();
    if (c == '{') return parse_object(v, depth);
    if (c == '[') return parse_array(v, depth);
    if (c == '"') {
      v->type = Type::kString;
      return parse_string(&v->string);
    }
    if (c == 't') {
      v->type = Type::kBool;
      v->boolean = true;
      return literal("true");
    }
    if (c == 'f') {
      v->type = Type::kBool;
      v->boolean = false;
      return literal("false");
    }
    if (c == 'n') {
      v->type = Type::kNull;
      return literal("null");
    }
    if (c == '-' || (c >= '0' && c <= '9')) return parse_number(v);
    return fail(std::string("unexpected character '") + c + "'");
  }

  bool parse_number(Value* v) {
    const std::size_t start = pos_;
    if (peek() == '-') advance();
    if (!(peek() >= '0' && peek() <= '9')) return fail("invalid number");
    while (peek() >= '0' && peek() <= '9') advance();
    if (peek() == '.') {
      advance();
      if (!(peek() >= '0' && peek() <= '9')) return fail("invalid number");
      while (peek() >= '0' && peek() <= '9') advance();
    }
    if (peek() == 'e' || peek() == 'E') {
      advance();
      if (peek() == '+' || peek() == '-') advance();
      if (!(peek() >= '0' && peek() <= '9')) return fail("invalid number");
      while (peek() >= '0' && peek() <= '9') advance();
    }
    const std::string token = text_.substr(start, pos_ - start);
    char* end = nullptr;
    // glibc's strtod is correctly rounded, so every target reads the same bits.
    const double d = std::strtod(token.c_str(), &end);
    if (end == nullptr || *end != '\0') return fail("invalid number");
    if (!(d > -1e300 && d < 1e300)) return fail("number out of range");
    v->type = Type::kNumber;
    v->number = d;
    return true;
  }

  bool parse_string(std::string* s) {
    advance();  // opening quote
    while (true) {
      if (at_end()) return fail("unterminated string");
      const char c = text_[pos_];
      if (c == '"') {
        advance();
        return true;
      }
      if (c == '\n') return fail("newline inside a string");
      if (c == '\\') {
        advance();
        if (at_end()) return fail("unterminated string");
        const char e = text_[pos_];
        switch (e) {
          case '"': s->push_back('"'); break;
          case '\\': s->push_back('\\'); break;
          case '/': s->push_back('/'); break;
          case 'n': s->push_back('\n'); break;
          case 't': s->push_back('\t'); break;
          case 'r': s->push_back('\r'); break;
          case 'b': s->push_back('\b'); break;
          case 'f': s->push_back('\f'); break;
          case 'u': {
            unsigned code = 0;
            for (int i = 0; i < 4; ++i) {
              advance();
              if (at_end()) return fail("bad \\u escape");
              const char h = text_[pos_];
              unsigned d = 0;
              if (h >= '0' && h <= '9') d = static_cast<unsigned>(h - '0');
              else if (h >= 'a' && h <= 'f') d = static_cast<unsigned>(h - 'a' + 10);
              else if (h >= 'A' && h <= 'F') d = static_cast<unsigned>(h - 'A' + 10);
              else return fail("bad \\u escape");
              code = code * 16 + d;
            }
            // World files are ASCII; other code points are kept as '?'.
            s->push_back(code < 128 ? static_cast<char>(code) : '?');
            break;
          }
          default: return fail("bad escape in string");
        }
        advance();
        continue;
      }
      s->push_back(c);
      advance();
    }
  }

  bool parse_array(Value* v, int depth) {
    v->type = Type::kArray;
    advance();
    skip_ws();
    if (peek() == ']') {
      advance();
      return true;
    }
    while (true) {
      skip_ws();
      Value item;
      if (!parse_value(&item, depth + 1)) return false;
      v->items.push_back(std::move(item));
      skip_ws();
      if (peek() == ',') {
        advance();
        continue;
      }
      if (peek() == ']') {
        advance();
        return true;
      }
      return fail("expected ',' or ']' in array");
    }
  }

  bool parse_object(Value* v, int depth) {
    v->type = Type::kObject;
    advance();
    skip_ws();
    if (peek() == '}') {
      advance();
      return true;
    }
    while (true) {
      skip_ws();
      if (peek() != '"') return fail("expected a quoted field name");
      std::string key;
      if (!parse_string(&key)) return false;
      for (const auto& f : v->fields) {
        if (f.first == key) return fail("duplicate field '" + key + "'");
      }
      skip_ws();
      if (peek() != ':') return fail("expected ':' after field name");
      advance();
      skip_ws();
      Value item;
      if (!parse_value(&item, depth + 1)) return false;
      v->fields.emplace_back(std::move(key), std::move(item));
      skip_ws();
      if (peek() == ',') {
        advance();
        continue;
      }
      if (peek() == '}') {
        advance();
        return true;
      }
      return fail("expected ',' or '}' in object");
    }
  }

  const std::string& text_;
  Error* err_;
  std::size_t pos_ = 0;
  std::size_t line_start_ = 0;
  int line_ = 1;
};

}  // namespace

const Value* Value::find(const std::string& key) const {
  for (const auto& f : fields) {
    if (f.first == key) return &f.second;
  }
  return nullptr;
}

bool parse(const std::string& text, Value* out, Error* err) {
  *out = Value();
  Parser p(text, err);
  return p.parse_document(out);
}

}  // namespace aibo::sim::json
