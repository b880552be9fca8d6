#include "effects/scene/tableau_file.hpp"

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <plume/scene_error.hpp>

#include "effects/scene/json_document.hpp"
#include "effects/scene/json_reader.hpp"
#include "effects/scene/text_file.hpp"

namespace plume {
namespace {

std::vector<double> numbers(const JsonNode& node) {
  std::vector<double> out;
  for (const JsonNode& item : node.elements()) out.push_back(item.number());
  return out;
}

// A name the accuracy command can take back in --method lists and print in its table.
void check_name(const JsonNode& node, const std::string& name) {
  if (name.empty()) node.fail("expected a non-empty name");
  for (char ch : name) {
    const bool word = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' ||
                      ch == '-' || ch == '.';
    if (!word) node.fail("expected a name of letters, digits, '_', '-' and '.', got " + node.value().dump());
  }
}

}  // namespace

ButcherTableau parse_tableau(std::string_view text, std::string_view source_name) {
  const std::string source(source_name);
  const nlohmann::json document = parse_json_document(text, source);
  const JsonNode root(document, "", source);
  const JsonObject o = root.object({"name", "c", "a", "b", "b_hat"});
  ButcherTableau t;
  const JsonNode name = o.at("name");
  t.name = name.string();
  check_name(name, t.name);
  t.c = numbers(o.at("c"));
  for (const JsonNode& row : o.at("a").elements()) t.a.push_back(numbers(row));
  t.b = numbers(o.at("b"));
  if (const auto b_hat = o.find("b_hat")) t.b_hat = numbers(*b_hat);
  if (const auto defect = t.find_defect()) {
    const nlohmann::json::json_pointer where(defect->where);
    JsonNode(document.at(where), defect->where, source).fail(defect->message);
  }
  return make_butcher_tableau(std::move(t.name), std::move(t.c), std::move(t.a), std::move(t.b), std::move(t.b_hat));
}

ButcherTableau load_tableau(const std::filesystem::path& path) {
  return parse_tableau(read_text_file(path, "tableau"), path.string());
}

}  // namespace plume
