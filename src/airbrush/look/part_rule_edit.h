// part_rule_edit: a look's part rules edited one part at a time, as the studio's Parts panel edits them. A
// part is given a look or a visibility by a rule of its own (its exact name), first in the list so that it
// wins over the globs after it; the rule holds only what differs from the look itself, so a part's rule
// reads as "this part, but with ...".
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "airbrush/geometry/mesh.h"
#include "airbrush/look/look.h"

namespace airbrush {

/// The index of the rule `part` follows under `look` (the first whose glob matches its name or material),
/// or none: it is drawn with the look itself.
std::optional<std::size_t> rule_of_part(const Look& look, const MeshPart& part);

/// The look `part` is drawn with (apply_rule of its rule, or the look without its rules), and whether it is
/// shown.
Look look_of_part(const Look& look, const MeshPart& part);
bool part_visible(const Look& look, const MeshPart& part);

/// A glob that matches exactly `name` (its *, ?, [ and \ escaped).
std::string exact_glob(const std::string& name);

/// Makes `part` drawn with `edited` (look_of_part's look, edited: its shading and line settings; its light,
/// background, blur and rules are the look's and are not read) and shown or not. The part's own rule (an
/// exact_glob of its name) is replaced or put first; its overrides are the keys of the shading and lines
/// sections where `edited` differs from the look itself (a changed list or image whole). Where the part
/// would look the same without it, its own rule is removed instead.
void set_part_look(Look& look, const MeshPart& part, const Look& edited, bool visible);

}  // namespace airbrush
