#pragma once
// A Butcher tableau from a JSON file, for `plume accuracy --tableau`:
//   {"name": "heun3", "c": [0, 0.333333333333333333, 0.666666666666666667],
//    "a": [[0, 0, 0], [0.333333333333333333, 0, 0], [0, 0.666666666666666667, 0]],
//    "b": [0.25, 0, 0.75], "b_hat": [...]}   (b_hat optional: an embedded pair)
// Every complaint names the file and the JSON path, as scene files do:
//   heun3.json: /a/0/1: A must be strictly lower-triangular ...
// The orders are found from the order conditions, not read.
#include <filesystem>
#include <string_view>

#include "core/butcher_tableau.hpp"

namespace plume {

// Reads a tableau from JSON text; `source` names it in error messages. Throws SceneError.
ButcherTableau parse_tableau(std::string_view text, std::string_view source);

// Reads a tableau file. An unreadable file throws SceneError
// `cannot read tableau file "x.json": No such file or directory`.
ButcherTableau load_tableau(const std::filesystem::path& path);

}  // namespace plume
