// The background writer: writes in the order given, a bounded queue, errors handed back to the caller.
#include "airbrush/core/background_writer.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <vector>

namespace airbrush {
namespace {

TEST(BackgroundWriter, WritesInOrderOnAThreadOfItsOwn) {
  std::vector<int> done;
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> elsewhere{true};
  {
    BackgroundWriter writer(2);
    for (int i = 0; i < 50; ++i)
      writer.push([&, i] {
        done.push_back(i);
        elsewhere = elsewhere && std::this_thread::get_id() != caller;
      });
    writer.finish();
    ASSERT_EQ(done.size(), 50u);
  }
  for (int i = 0; i < 50; ++i) EXPECT_EQ(done[i], i);
  EXPECT_TRUE(elsewhere);
}

TEST(BackgroundWriter, NoMoreThanTheBoundWaitWhileOneIsWritten) {
  std::atomic<int> pushed{0}, written{0}, most_ahead{0};
  BackgroundWriter writer(1);
  for (int i = 0; i < 8; ++i) {
    writer.push([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      ++written;
    });
    ++pushed;
    most_ahead = std::max(most_ahead.load(), pushed - written);
  }
  writer.finish();
  EXPECT_EQ(written, 8);
  EXPECT_LE(most_ahead, 2) << "one being written and one waiting";
}

TEST(BackgroundWriter, TheFirstErrorComesBackAndNothingIsWrittenAfterIt) {
  std::vector<int> done;
  BackgroundWriter writer(4);
  writer.push([&] { done.push_back(0); });
  writer.push([&] { throw std::runtime_error("disk full"); });
  writer.push([&] { done.push_back(2); });
  try {
    writer.finish();
    FAIL() << "the error was lost";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "disk full");
  }
  EXPECT_EQ(done, std::vector<int>{0});
  EXPECT_THROW(writer.push([&] { done.push_back(3); }), std::runtime_error) << "and to the next push";
  EXPECT_EQ(done, std::vector<int>{0});
}

TEST(BackgroundWriter, DestroyedUnfinishedItStillWritesWhatWasQueued) {
  std::atomic<int> written{0};
  {
    BackgroundWriter writer;
    for (int i = 0; i < 5; ++i) writer.push([&] { ++written; });
    BackgroundWriter failing;
    failing.push([] { throw std::runtime_error("dropped: a destructor does not throw"); });
  }
  EXPECT_EQ(written, 5);
}

}  // namespace
}  // namespace airbrush
