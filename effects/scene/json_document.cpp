#include "effects/scene/json_document.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include <plume/scene_error.hpp>

namespace plume {
namespace {

using json = nlohmann::json;

// Deepest nesting of arrays and objects a document may have. Scenes need six levels; the
// limit keeps the recursive walks over a document (copies, dumps) off the end of the stack
// whatever a file holds.
constexpr std::size_t kMaxNesting = 64;

// 1-based line and column of the byte at `offset` (0-based) of `text`.
struct TextPosition {
  std::size_t line = 1;
  std::size_t column = 1;
};

TextPosition position_of(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const std::string_view before = text.substr(0, offset);
  const std::size_t line_start = before.rfind('\n');
  TextPosition p;
  p.line = 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
  p.column = line_start == std::string_view::npos ? offset + 1 : offset - line_start;
  return p;
}

// nlohmann's messages read "[json.exception.parse_error.101] parse error at line 3,
// column 14: syntax error while parsing ...": keep what follows the position, since the
// position is reported (from the byte offset) in Plume's own format.
std::string reason_of(const json::exception& e) {
  const std::string_view what = e.what();
  const std::size_t parse_error = what.find("parse error");
  const std::size_t colon = parse_error == std::string_view::npos ? parse_error : what.find(": ", parse_error);
  if (colon == std::string_view::npos) return std::string(what);
  return std::string(what.substr(colon + 2));
}

// Builds the document from nlohmann's SAX events, keeping the JSON pointer of the value
// being read so that a duplicate key or an overflowing number can be named by its path.
class DocumentBuilder {
 public:
  DocumentBuilder(json& root, std::string_view text, std::string_view source)
      : root_(root), text_(text), source_(source) {}

  bool null() { return add(nullptr); }
  bool boolean(bool value) { return add(value); }
  bool number_integer(json::number_integer_t value) { return add(value); }
  bool number_unsigned(json::number_unsigned_t value) { return add(value); }
  bool number_float(json::number_float_t value, const std::string& /*text*/) { return add(value); }
  bool string(json::string_t& value) { return add(std::move(value)); }
  bool binary(json::binary_t& value) { return add(std::move(value)); }

  bool start_object(std::size_t /*elements*/) { return open(json::object()); }
  bool start_array(std::size_t /*elements*/) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(json::string_t& key) {
    Level& level = stack_.back();
    if (level.container->contains(key)) {
      throw SceneError(source_ + ": " + json_pointer_child(level.pointer, key) + ": duplicate key");
    }
    level.key = std::move(key);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& token, const json::exception& e) {
    // nlohmann reports a float literal beyond double range (1e999) as out_of_range 406
    // instead of reading it as infinity: a value error, named by its path like the others.
    if (e.id == 406) {
      throw SceneError(source_ + ": " + pointer_of_next_value() + ": expected a finite number, got " + token);
    }
    // `position` counts bytes read, the offending one included (1-based).
    const TextPosition p = position_of(text_, position == 0 ? 0 : position - 1);
    throw SceneError(source_ + ":" + std::to_string(p.line) + ":" + std::to_string(p.column) +
                     ": malformed JSON: " + reason_of(e));
  }

 private:
  struct Level {
    json* container;
    std::string pointer;
    std::string key;  // objects: the key whose value comes next
  };

  std::string pointer_of_next_value() const {
    if (stack_.empty()) return "";
    const Level& level = stack_.back();
    if (level.container->is_array()) {
      return json_pointer_child(level.pointer, std::to_string(level.container->size()));
    }
    return json_pointer_child(level.pointer, level.key);
  }

  // Places a value where the document is being read and returns it.
  json* place(json&& value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Level& level = stack_.back();
    if (level.container->is_array()) {
      level.container->push_back(std::move(value));
      return &level.container->back();
    }
    json& slot = (*level.container)[level.key];
    slot = std::move(value);
    return &slot;
  }

  bool add(json&& value) {
    place(std::move(value));
    return true;
  }

  bool open(json&& container) {
    std::string pointer = pointer_of_next_value();
    if (stack_.size() == kMaxNesting) {
      throw SceneError(source_ + ": " + pointer + ": malformed JSON: arrays and objects nested deeper than " +
                       std::to_string(kMaxNesting) + " levels");
    }
    stack_.push_back(Level{place(std::move(container)), std::move(pointer), {}});
    return true;
  }

  bool close() {
    stack_.pop_back();
    return true;
  }

  json& root_;
  std::string_view text_;
  std::string source_;
  std::vector<Level> stack_;
};

}  // namespace

std::string json_pointer_child(std::string_view parent, std::string_view key) {
  std::string pointer(parent);
  pointer += '/';
  for (char c : key) {
    if (c == '~') {
      pointer += "~0";
    } else if (c == '/') {
      pointer += "~1";
    } else {
      pointer += c;
    }
  }
  return pointer;
}

json parse_json_document(std::string_view text, std::string_view source) {
  json document;
  DocumentBuilder builder(document, text, source);
  json::sax_parse(text, &builder, json::input_format_t::json, /*strict=*/true, /*ignore_comments=*/true);
  return document;
}

}  // namespace plume
