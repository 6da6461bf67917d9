#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "tuning/pso/thread_pool.hpp"

namespace blocksim::pso {
namespace {

TEST(ThreadPool, RunsEveryIndexExactlyOnce) {
  for (const unsigned threads : {1u, 2u, 4u}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    std::vector<std::atomic<int>> hits(1000);
    std::atomic<bool> bad_worker{false};
    pool.parallel_for(hits.size(), [&](std::size_t i, unsigned worker) {
      hits[i].fetch_add(1);
      if (worker >= threads) bad_worker = true;
    });
    for (const auto& h : hits) ASSERT_EQ(h.load(), 1);
    EXPECT_FALSE(bad_worker.load());
  }
}

TEST(ThreadPool, SizeOneRunsOnTheCallingThread) {
  ThreadPool pool(1);
  const auto me = std::this_thread::get_id();
  bool other = false;
  pool.parallel_for(10, [&](std::size_t, unsigned) { other |= std::this_thread::get_id() != me; });
  EXPECT_FALSE(other);
}

TEST(ThreadPool, ZeroThreadsMeansAllCores) {
  ThreadPool pool(0);
  EXPECT_EQ(pool.size(), std::max(1u, std::thread::hardware_concurrency()));
}

TEST(ThreadPool, ManyRoundsLoseNoWork) {
  ThreadPool pool(3);
  std::atomic<long> total{0};
  for (int round = 0; round < 2000; ++round)
    pool.parallel_for(static_cast<std::size_t>(round % 7),
                      [&](std::size_t i, unsigned) { total.fetch_add(static_cast<long>(i) + 1); });
  long expected = 0;
  for (int round = 0; round < 2000; ++round) {
    const int n = round % 7;
    expected += n * (n + 1) / 2;
  }
  EXPECT_EQ(total.load(), expected);
}

TEST(ThreadPool, RethrowsTheFirstExceptionAfterRunningEverything) {
  ThreadPool pool(2);
  std::atomic<int> ran{0};
  EXPECT_THROW(pool.parallel_for(50,
                                 [&](std::size_t i, unsigned) {
                                   ran.fetch_add(1);
                                   if (i % 10 == 3) throw std::runtime_error("boom");
                                 }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 50);
  // Still usable.
  std::atomic<int> again{0};
  pool.parallel_for(5, [&](std::size_t, unsigned) { again.fetch_add(1); });
  EXPECT_EQ(again.load(), 5);
}

}  // namespace
}  // namespace blocksim::pso
