#include "airbrush/look/part_rule_edit.h"

#include <algorithm>

#include "airbrush/geometry/mesh_parts.h"
#include "airbrush/look/internal/look_sections.h"

namespace airbrush {
namespace {

Look without_rules(Look look) {
  look.parts.clear();
  return look;
}

/// The keys of object `edited` whose values differ from `base`'s: objects compared key by key (a key of
/// `atomic` whole), anything else whole. Null where nothing differs.
nlohmann::json changes(const nlohmann::json& base, const nlohmann::json& edited,
                       std::initializer_list<const char*> atomic) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, value] : edited.items()) {
    const auto was = base.find(key);
    if (was != base.end() && *was == value) continue;
    const bool whole = std::find(atomic.begin(), atomic.end(), key) != atomic.end();
    if (!whole && was != base.end() && was->is_object() && value.is_object()) {
      nlohmann::json inner = changes(*was, value, {});
      if (!inner.is_null()) out[key] = std::move(inner);
    } else {
      out[key] = value;
    }
  }
  return out.empty() ? nlohmann::json(nullptr) : out;
}

}  // namespace

std::optional<std::size_t> rule_of_part(const Look& look, const MeshPart& part) {
  for (std::size_t r = 0; r < look.parts.size(); ++r)
    if (part_matches(part, look.parts[r].match)) return r;
  return std::nullopt;
}

Look look_of_part(const Look& look, const MeshPart& part) {
  const std::optional<std::size_t> r = rule_of_part(look, part);
  if (!r) return without_rules(look);
  return apply_rule(look, look.parts[*r], look_name(look), "parts[" + std::to_string(*r) + "]");
}

bool part_visible(const Look& look, const MeshPart& part) {
  const std::optional<std::size_t> r = rule_of_part(look, part);
  return !r || look.parts[*r].visible;
}

std::string exact_glob(const std::string& name) {
  std::string glob;
  for (const char c : name) {
    if (c == '*' || c == '?' || c == '[' || c == '\\') glob += '\\';
    glob += c;
  }
  return glob;
}

void set_part_look(Look& look, const MeshPart& part, const Look& edited, bool visible) {
  const std::string own = exact_glob(part.name);
  std::erase_if(look.parts, [&](const PartRule& r) { return r.match == own; });
  // Only what differs from the look itself; the rest follows it.
  Look drawn = edited;
  drawn.light = look.light, drawn.background = look.background, drawn.blur_pixels = look.blur_pixels;
  drawn.parts.clear();
  if (look_of_part(look, part) == drawn && part_visible(look, part) == visible) return;
  const Look base = without_rules(look);
  PartRule rule{own, visible,
                changes(detail::shading_json(base), detail::shading_json(drawn), {"image", "regions"}),
                changes(detail::lines_json(base), detail::lines_json(drawn), {})};
  look.parts.insert(look.parts.begin(), std::move(rule));
}

}  // namespace airbrush
