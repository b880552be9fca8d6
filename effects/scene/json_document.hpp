#pragma once
// Turns scene text into a JSON document, or a SceneError that says where the text went
// wrong: "rain.json:3:14: malformed JSON: <what>". Beyond plain JSON it accepts comments
// (scene files are written by hand) and rejects what a DOM would silently lose or bend:
// a key given twice in one object, and a number too large for a double.
#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

namespace plume {

// Parses `text`; `source` names it in error messages.
nlohmann::json parse_json_document(std::string_view text, std::string_view source);

// JSON pointer (RFC 6901) of `key` inside the value at `parent`: "/" + key, with "~" and
// "/" escaped as "~0" and "~1".
std::string json_pointer_child(std::string_view parent, std::string_view key);

}  // namespace plume
