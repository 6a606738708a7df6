#include "document_session.h"

#include <filesystem>

#include "airbrush/core/atomic_file.h"
#include "airbrush/core/json_object.h"
#include "airbrush/core/user_folders.h"

namespace airbrush::studio {
namespace {

namespace fs = std::filesystem;

std::string recent_path() {
  return user_config_dir() + "/recent.json";
}
std::string layout_path() {
  return user_config_dir() + "/studio_layout.json";
}

}  // namespace

DocumentSession::DocumentSession(std::string recovery, bool remember)
    : recovery_(std::move(recovery)), remember_(remember) {
  if (fs::exists(recent_path())) {
    try {
      for (const auto& p : read_json_file(recent_path(), "the recent files"))
        recent_.push_back(p.get<std::string>());
    } catch (const std::exception&) {
      // A damaged list of recent files is no reason not to start: it is rewritten on the next open.
    }
  }
  if (remember_) layout = stored_layout_ = read_layout(layout_path());
}

void DocumentSession::opened(const std::string& look_path) {
  look_path_ = look_path;
  history_.reset(doc_);
  saved_ = autosaved_ = doc_;
}

void DocumentSession::saved(const std::string& look_path) {
  look_path_ = look_path;
  saved_ = doc_;
}

void DocumentSession::autosave_if_due(std::chrono::seconds every) {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_autosave_ < every) return;
  last_autosave_ = now;
  if (doc_ == autosaved_) return;
  try {
    write_recovery(doc_, recovery_);
    autosaved_ = doc_;
  } catch (const std::exception&) {
    // A failed autosave must not interrupt the user; the next one tries again.
  }
}

std::optional<StudioDocument> DocumentSession::take_recovered() {
  if (!remember_ || recovery_read_) return std::nullopt;
  recovery_read_ = true;
  std::optional<StudioDocument> recovered = read_recovery(recovery_);
  if (recovered && *recovered == doc_) return std::nullopt;
  return recovered;
}

void DocumentSession::end_cleanly() {
  std::error_code ec;
  fs::remove(recovery_, ec);
}

void DocumentSession::remember_recent(const std::string& path) {
  std::error_code ec;
  const std::string full = path.rfind("builtin:", 0) == 0 ? path : fs::absolute(path, ec).string();
  std::erase(recent_, full);
  recent_.push_front(full);
  while (recent_.size() > 10) recent_.pop_back();
  try {
    fs::create_directories(fs::path(recent_path()).parent_path());
    write_file_atomically(recent_path(),
                          nlohmann::json(std::vector<std::string>(recent_.begin(), recent_.end())).dump(1));
  } catch (const std::exception&) {
    // Recent files are a convenience; failing to store them is not worth a message.
  }
}

void DocumentSession::store_layout_if_changed(bool busy) {
  if (!remember_ || layout == stored_layout_ || busy) return;
  stored_layout_ = layout;
  try {
    write_layout(layout, layout_path());
  } catch (const std::exception&) {
    // The layout is a convenience; failing to store it is not worth a message.
  }
}

}  // namespace airbrush::studio
