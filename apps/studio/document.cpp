#include "document.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "airbrush/core/atomic_file.h"
#include "airbrush/core/error.h"
#include "airbrush/core/json_object.h"
#include "airbrush/core/json_text.h"
#include "airbrush/core/user_folders.h"

namespace airbrush::studio {

namespace fs = std::filesystem;

namespace {
// A regions look in the studio keeps its capture in the document, not in a spec file yet; the session JSON
// marks that, so the look inside it still validates.
constexpr const char* kInDocument = "(the capture in this session)";
}  // namespace

nlohmann::json StudioDocument::to_json() const {
  RegionsSpec spec;
  spec.art = art_path;
  spec.regions = regions;
  Look stored = look;
  if (stored.source == ShadingSource::regions && stored.regions_path.empty())
    stored.regions_path = kInDocument;
  nlohmann::json j = {{"mesh", mesh}, {"look", airbrush::to_json(stored)}};
  j["capture"] = airbrush::to_json(spec);
  return j;
}

StudioDocument StudioDocument::from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object() || !j.contains("look") || !j.contains("mesh"))
    throw Error(where, "not a studio session");
  StudioDocument doc;
  doc.mesh = j.at("mesh").get<std::string>();
  doc.look = parse_look(j.at("look"), where, "");
  if (doc.look.regions_path == kInDocument) doc.look.regions_path.clear();
  if (j.contains("capture")) {
    const auto& c = j.at("capture");
    doc.art_path = c.value("art", "");
    if (c.contains("regions") && !c.at("regions").empty()) {
      nlohmann::json spec = c;
      if (spec["art"].get<std::string>().empty()) spec["art"] = "unset";
      doc.regions = parse_regions_spec(spec, where, "").regions;
    }
  }
  return doc;
}

bool UndoHistory::commit(const StudioDocument& doc) {
  if (doc == states_[index_]) return false;
  states_.resize(index_ + 1);
  states_.push_back(doc);
  if (states_.size() > kLimit) states_.erase(states_.begin());
  index_ = states_.size() - 1;
  return true;
}

const StudioDocument& UndoHistory::undo() {
  if (can_undo()) --index_;
  return states_[index_];
}

const StudioDocument& UndoHistory::redo() {
  if (can_redo()) ++index_;
  return states_[index_];
}

void UndoHistory::reset(StudioDocument doc) {
  states_.assign(1, std::move(doc));
  index_ = 0;
}

void save_document_look(const StudioDocument& doc, const std::string& look_path) {
  Look look = doc.look;
  if (look.source == ShadingSource::regions) {
    if (doc.regions.empty()) throw Error(look_path, "the capture has no triangles to save");
    RegionsSpec spec;
    spec.art = fs::absolute(doc.art_path).string();
    spec.size = look.map_size;
    spec.parameterization = look.parameterization;
    spec.regions = doc.regions;
    const std::string spec_path = look_path + ".regions.json";
    write_file_atomically(spec_path, dump_in_order(airbrush::to_json(spec), {}, 2) + "\n");
    look.regions_path = fs::absolute(spec_path).string();
  }
  save_look(look, look_path);
}

void write_recovery(const StudioDocument& doc, const std::string& path) {
  fs::create_directories(fs::path(path).parent_path());
  write_file_atomically(path, dump_in_order(doc.to_json(), {}, 1) + "\n");
}

std::optional<StudioDocument> read_recovery(const std::string& path) {
  if (!fs::exists(path)) return std::nullopt;
  try {
    return StudioDocument::from_json(read_json_file(path, "a recovery file"), path);
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged recovery file offers nothing to recover
  }
}

StudioLayout read_layout(const std::string& path) {
  StudioLayout layout;
  if (!fs::exists(path)) return layout;
  try {
    const nlohmann::json j = read_json_file(path, "the studio's layout");  // JsonObject keeps a reference
    JsonObject o(j, path, "");
    layout.capture_height = std::clamp(o.optional_float("capture_height", layout.capture_height),
                                       StudioLayout::kMinCaptureHeight, StudioLayout::kMaxCaptureHeight);
  } catch (const std::exception&) {
    return StudioLayout{};  // a damaged layout: the default one, and the next change rewrites it
  }
  return layout;
}

void write_layout(const StudioLayout& layout, const std::string& path) {
  fs::create_directories(fs::path(path).parent_path());
  write_file_atomically(path, dump_in_order({{"capture_height", layout.capture_height}}, {}, 1) + "\n");
}

std::string default_recovery_path() {
  return user_cache_dir() + "/recovery.json";
}

}  // namespace airbrush::studio
