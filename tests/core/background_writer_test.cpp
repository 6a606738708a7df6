// The background writer: writes in the order given, a bounded queue that never holds the caller up,
// errors handed back to the caller.
#include "airbrush/core/background_writer.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace airbrush {
namespace {

TEST(BackgroundWriter, WritesInOrderOnAThreadOfItsOwn) {
  std::vector<int> done;
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> elsewhere{true};
  std::atomic<int> count{0};
  {
    BackgroundWriter writer(64);  // room for all: none is done on the caller's thread
    for (int i = 0; i < 50; ++i)
      writer.push([&, i] {
        done.push_back(i);
        elsewhere = elsewhere && std::this_thread::get_id() != caller;
        ++count;
      });
    // The writer's thread gets on while this one sleeps (finish() would do what is left here).
    for (int k = 0; k < 2000 && count < 50; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(5));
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

// Holds a writer's thread: its first write waits (once it has started there) until release().
class Stall {
 public:
  explicit Stall(BackgroundWriter& writer, std::atomic<int>* written = nullptr) {
    writer.push([this, written] {
      std::unique_lock lock(mutex_);
      started_ = true;
      changed_.notify_all();
      changed_.wait(lock, [&] { return released_; });
      if (written) ++*written;
    });
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return started_; });
  }
  ~Stall() { release(); }  // a failed expectation must not leave the writer waiting forever
  void release() {
    {
      std::lock_guard lock(mutex_);
      released_ = true;
    }
    changed_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool started_ = false, released_ = false;
};

// A writer that cannot get on (as one at idle priority on a busy machine) does not hold the caller up:
// with the queue full, the caller does the oldest waiting write itself, in order, and goes on.
TEST(BackgroundWriter, AStalledWriterDoesNotHoldTheCallerUp) {
  std::vector<int> on_caller;
  std::atomic<int> written{0};
  const std::thread::id caller = std::this_thread::get_id();
  BackgroundWriter writer(1);
  Stall stall(writer, &written);  // the first write holds the writer's thread
  for (int i = 1; i < 10; ++i)
    writer.push([&, i] {
      if (std::this_thread::get_id() == caller) on_caller.push_back(i);
      ++written;
    });
  EXPECT_EQ(written, 8) << "writes 1 to 8 done on the caller's thread while the first is stalled";
  EXPECT_EQ(on_caller, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
  stall.release();
  writer.finish();
  EXPECT_EQ(written, 10);
}

// Done on the caller's thread behind a stalled writer, so that the order is certain: the error comes back
// from the push that met it, nothing is queued after it, and what was queued behind it is not written.
TEST(BackgroundWriter, TheFirstErrorComesBackAndNothingIsWrittenAfterIt) {
  std::vector<int> done;
  BackgroundWriter writer(2);
  Stall stall(writer);
  writer.push([&] { done.push_back(1); });
  writer.push([&] { throw std::runtime_error("disk full"); });
  writer.push([&] { done.push_back(3); });  // full: 1 is done here
  try {
    writer.push([&] { done.push_back(4); });  // full: the failing one is done here
    FAIL() << "the error was lost";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "disk full");
  }
  EXPECT_THROW(writer.push([&] { done.push_back(5); }), std::runtime_error) << "and to the next push";
  stall.release();
  EXPECT_THROW(writer.finish(), std::runtime_error) << "and to finish()";
  EXPECT_EQ(done, std::vector<int>{1}) << "3, queued behind the error, is dropped";
}

// In turn (a video's frames): each write on the writer's thread, one at a time, in order, the caller
// waiting where the queue is full, even behind a stalled writer.
TEST(BackgroundWriter, InTurnWritesOneAtATimeInOrderOnItsThread) {
  std::vector<int> done;
  std::atomic<int> running{0}, most_at_once{0};
  std::atomic<bool> elsewhere{true};
  const std::thread::id caller = std::this_thread::get_id();
  BackgroundWriter writer(1, /*in_turn=*/true);
  for (int i = 0; i < 20; ++i)
    writer.push([&, i] {
      most_at_once = std::max(most_at_once.load(), ++running);
      elsewhere = elsewhere && std::this_thread::get_id() != caller;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      done.push_back(i);
      --running;
    });
  writer.finish();
  ASSERT_EQ(done.size(), 20u);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(done[std::size_t(i)], i);
  EXPECT_EQ(most_at_once, 1);
  EXPECT_TRUE(elsewhere) << "none on the caller's thread";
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
