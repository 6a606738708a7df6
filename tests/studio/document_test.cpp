#include <gtest/gtest.h>

#include "../test_support.h"
#include "airbrush/core/error.h"
#include "document.h"
#include "document_session.h"

namespace airbrush::studio {
namespace {

StudioDocument with_triangle() {
  StudioDocument d;
  d.art_path = "/tmp/art.png";
  Region r;
  r.source = {glm::vec2(0, 0), glm::vec2(50, 0), glm::vec2(0, 50)};
  r.target = {glm::vec3(0, 0, 1), glm::vec3(0.6f, 0, 0.8f), glm::vec3(0, 0.6f, 0.8f)};
  d.regions.push_back(r);
  d.look.source = ShadingSource::regions;
  return d;
}

TEST(UndoHistory, EveryCommittedEditUndoesAndRedoes) {
  StudioDocument a;
  UndoHistory h(a);
  EXPECT_FALSE(h.commit(a)) << "no change, nothing recorded";
  StudioDocument b = a;
  b.look.crease_degrees = 20.0f;
  EXPECT_TRUE(h.commit(b));
  StudioDocument c = b;
  c.look.line(LineKind::ridge).width = 7.0f;
  h.commit(c);
  EXPECT_EQ(h.undo(), b);
  EXPECT_EQ(h.undo(), a);
  EXPECT_FALSE(h.can_undo());
  EXPECT_EQ(h.redo(), b);
  // A new edit after undoing drops the redo states.
  StudioDocument d = b;
  d.look.blur_pixels = 3.0f;
  h.commit(d);
  EXPECT_FALSE(h.can_redo());
  EXPECT_EQ(h.undo(), b);
}

TEST(StudioDocument, EqualityIsFieldByField) {
  const StudioDocument a = with_triangle();
  EXPECT_EQ(a, with_triangle()) << "two documents built alike are equal";
  // Every kind of field counts: a nested float, an optional, a capture vertex, a path, a part rule.
  StudioDocument b = a;
  b.look.strokes.hidden_dash_pixels = 3.0f;
  EXPECT_NE(a, b);
  b = a;
  b.look.post.rim.reset();
  EXPECT_NE(a, b);
  b = a;
  b.regions[0].source[1].x += 1e-3f;
  EXPECT_NE(a, b);
  b = a;
  b.art_path += "x";
  EXPECT_NE(a, b);
  b = a;
  b.look.parts.push_back(PartRule{"eye*", false, nullptr, nullptr});
  EXPECT_NE(a, b);
  StudioDocument c = b;
  c.look.parts[0].lines = {{"crease_degrees", 20}};
  EXPECT_NE(b, c) << "a rule's overrides";
  // And a round trip through the recovery file's JSON gives back an equal document.
  EXPECT_EQ(StudioDocument::from_json(a.to_json(), "test"), a);
}

TEST(StudioDocument, RoundTripsThroughJsonWithItsCapture) {
  const StudioDocument d = with_triangle();
  const StudioDocument back = StudioDocument::from_json(d.to_json(), "test");
  EXPECT_EQ(back, d);
  EXPECT_EQ(back.regions.size(), 1u);
  EXPECT_THROW(StudioDocument::from_json(nlohmann::json::parse("[1]"), "x"), Error);
}

TEST(StudioDocument, RecoveryFileAndLookSaving) {
  const auto dir = test::output_dir("studio_document");
  const StudioDocument d = with_triangle();
  write_recovery(d, (dir / "cache/recovery.json").string());
  const auto back = read_recovery((dir / "cache/recovery.json").string());
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(*back, d);
  EXPECT_FALSE(read_recovery((dir / "missing.json").string()).has_value());
  test::write_file(dir / "garbage.json", "{{{");
  EXPECT_FALSE(read_recovery((dir / "garbage.json").string()).has_value());
  // A regions look saves its capture beside it, and the saved look loads back to the same capture.
  save_document_look(d, (dir / "look.json").string());
  const Look look = load_look((dir / "look.json").string());
  EXPECT_EQ(look.source, ShadingSource::regions);
  EXPECT_EQ(load_regions_spec(look.regions_path).regions.size(), 1u);
  StudioDocument empty;
  empty.look.source = ShadingSource::regions;
  EXPECT_THROW(save_document_look(empty, (dir / "empty.json").string()), Error);
}

TEST(StudioLayout, RoundTripsAndBadValuesGiveTheDefaultOrTheNearestHeight) {
  const auto dir = test::output_dir("studio_layout");
  const StudioLayout defaults;
  EXPECT_EQ(read_layout((dir / "missing.json").string()), defaults);
  StudioLayout tall;
  tall.capture_height = 512.5f;
  write_layout(tall, (dir / "config/layout.json").string());
  EXPECT_EQ(read_layout((dir / "config/layout.json").string()), tall);
  struct Case {
    const char* text;
    float height;
  };
  for (const Case& c : {Case{"{{{", defaults.capture_height}, Case{"[1, 2]", defaults.capture_height},
                        Case{R"({"capture_height": "tall"})", defaults.capture_height},
                        Case{R"({"capture_height": 5})", StudioLayout::kMinCaptureHeight},
                        Case{R"({"capture_height": 1e30})", StudioLayout::kMaxCaptureHeight},
                        Case{R"({"capture_height": 1e400})", defaults.capture_height}}) {
    test::write_file(dir / "bad.json", c.text);
    EXPECT_EQ(read_layout((dir / "bad.json").string()).capture_height, c.height) << c.text;
  }
}

TEST(StudioDocument, SavesReplaceTheOldFileRatherThanWritingIntoIt) {
  const auto dir = test::output_dir("studio_replace");
  const StudioDocument d = with_triangle();
  test::expect_save_replaces(dir / "layout.json", [&] { write_layout({}, (dir / "layout.json").string()); });
  test::expect_save_replaces(dir / "recovery.json",
                             [&] { write_recovery(d, (dir / "recovery.json").string()); });
  test::expect_save_replaces(dir / "look.json", [&] { save_document_look(d, (dir / "look.json").string()); });
  // The capture saved beside the look, too.
  test::expect_save_replaces(dir / "look.json.regions.json",
                             [&] { save_document_look(d, (dir / "look.json").string()); });
}

// The session: undo over its document, the unsaved-changes state, the autosave and the recent files, in a
// config folder of the test's own.
TEST(DocumentSession, UndoSavedStateAutosaveAndRecentFiles) {
  const auto dir = test::output_dir("document_session");
  setenv("XDG_CONFIG_HOME", (dir / "config").c_str(), 1);
  const std::string recovery = (dir / "recovery.json").string();
  std::filesystem::remove(recovery);
  DocumentSession session(recovery, true);
  session.opened("");
  EXPECT_FALSE(session.unsaved());
  EXPECT_FALSE(session.take_recovered().has_value()) << "no crash left anything";
  session.doc().look.crease_degrees = 71.0f;
  EXPECT_TRUE(session.unsaved());
  session.commit();
  EXPECT_TRUE(session.can_undo());
  EXPECT_EQ(session.undo().look.crease_degrees, default_look().crease_degrees);
  session.doc() = session.redo();
  session.saved((dir / "look.json").string());
  EXPECT_FALSE(session.unsaved());
  EXPECT_EQ(session.look_path(), (dir / "look.json").string());

  session.autosave_if_due(std::chrono::seconds(0));
  const std::optional<StudioDocument> written = read_recovery(recovery);
  ASSERT_TRUE(written.has_value()) << "a changed document is autosaved";
  EXPECT_EQ(written->look.crease_degrees, 71.0f);
  // Another session finds it, unless it is what that session holds already.
  DocumentSession next(recovery, true);
  EXPECT_TRUE(next.take_recovered().has_value());
  EXPECT_FALSE(next.take_recovered().has_value()) << "offered once";
  DocumentSession scripted(recovery, false);
  EXPECT_FALSE(scripted.take_recovered().has_value()) << "a scripted session is offered nothing";
  session.end_cleanly();
  EXPECT_FALSE(std::filesystem::exists(recovery));

  for (int i = 0; i < 12; ++i) session.remember_recent("builtin:mesh" + std::to_string(i % 11));
  ASSERT_EQ(session.recent().size(), 10u) << "at most ten";
  EXPECT_EQ(session.recent().front(), "builtin:mesh0") << "the newest first, once";
  EXPECT_EQ(DocumentSession(recovery, true).recent(), session.recent()) << "stored between sessions";
}

}  // namespace
}  // namespace airbrush::studio
