// The triple buffer hands the newest value over, never a torn one, and never blocks.
#include "app/gui/snapshot_exchange.hpp"

#include <atomic>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace sievelab {
namespace {

TEST(SnapshotExchange, NothingToTakeBeforeTheFirstPublication) {
  TripleBuffer<int> buffer;
  EXPECT_FALSE(buffer.acquire());
  EXPECT_EQ(buffer.front(), 0);
  EXPECT_EQ(buffer.published_count(), 0u);
}

TEST(SnapshotExchange, ReaderGetsTheNewestAndKeepsItUntilTheNext) {
  TripleBuffer<int> buffer;
  for (int v : {1, 2, 3}) {
    buffer.back() = v;
    buffer.publish();
  }
  ASSERT_TRUE(buffer.acquire());
  EXPECT_EQ(buffer.front(), 3);  // 1 and 2 were replaced: the UI wants the newest only
  EXPECT_FALSE(buffer.acquire());
  EXPECT_EQ(buffer.front(), 3);
  buffer.back() = 4;
  buffer.publish();
  EXPECT_EQ(buffer.front(), 3);  // front is the reader's until it asks again
  ASSERT_TRUE(buffer.acquire());
  EXPECT_EQ(buffer.front(), 4);
  EXPECT_EQ(buffer.published_count(), 4u);
}

TEST(SnapshotExchange, WriterNeverWritesIntoTheReadersSlot) {
  TripleBuffer<int> buffer;
  buffer.back() = 1;
  buffer.publish();
  ASSERT_TRUE(buffer.acquire());
  const int* reading = &buffer.front();
  for (int v = 2; v < 20; ++v) {  // however often the writer publishes meanwhile
    EXPECT_NE(&buffer.back(), reading);
    buffer.back() = v;
    buffer.publish();
    EXPECT_EQ(*reading, 1);
  }
}

// A payload whose parts must agree: a torn read (half old, half new) would show.
struct Payload {
  std::vector<long> values;  // all equal to `tag`
  long tag = 0;
};

TEST(SnapshotExchange, TwoThreadsSeeWholeValuesInOrder) {
  TripleBuffer<Payload> buffer;
  constexpr long kCount = 20000;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (long i = 1; i <= kCount; ++i) {
      Payload& p = buffer.back();
      p.tag = i;
      p.values.assign(64 + static_cast<std::size_t>(i % 7), i);
      buffer.publish();
    }
    done.store(true);
  });
  long last = 0, seen = 0, torn = 0, backwards = 0;
  while (true) {
    const bool finished = done.load();
    if (buffer.acquire()) {
      const Payload& p = buffer.front();
      for (long v : p.values) torn += v != p.tag;
      backwards += p.tag <= last;
      last = p.tag;
      ++seen;
    }
    if (finished && !buffer.acquire()) break;
  }
  writer.join();
  if (buffer.acquire()) last = buffer.front().tag;
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(backwards, 0);
  EXPECT_EQ(last, kCount);  // the last publication is never lost
  EXPECT_GE(seen, 1);
}

}  // namespace
}  // namespace sievelab
