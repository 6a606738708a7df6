// JSON as people write it: numbers that came from floats in their shortest form, keys in a readable order.
//
// nlohmann::json holds numbers as doubles, so a float such as 0.8f prints as 0.800000011920929. The files
// airbrush writes (looks, documents) hold floats only, so they are written as the shortest decimal that reads
// back as the same float.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace airbrush {

/// The double nearest the shortest decimal that reads back as `f` (0.8f gives 0.8): a value that a reader
/// of doubles (Python, JavaScript) shows as a person would write it, and that still converts back to `f`.
double float_as_written(float f);

/// Replaces every floating-point number in `j`, at any depth, by float_as_written of its float value.
/// For JSON whose numbers all came from floats.
void write_floats_as_written(nlohmann::json& j);

/// `j` as text indented by `indent` spaces (compact below 0), each object's keys in the order of
/// `key_order` (a key's first place in it), then any others alphabetically, and each floating-point number
/// as the shortest decimal that reads back as the same float. Stable: the same value always gives the same
/// text.
std::string dump_in_order(const nlohmann::json& j, std::span<const std::string_view> key_order, int indent);

}  // namespace airbrush
