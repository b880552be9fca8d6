#include "core/pass_team.hpp"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <thread>
#include <vector>

namespace plume {
namespace {

// Every item of every pass is visited exactly once, in whole blocks, whatever the sizes and
// however many threads the arena lends, and each pass is finished when pass() returns.
TEST(PassTeam, RunsEveryBlockOnceAtAnyThreadCount) {
  for (int threads : {1, 2, 3, 8}) {
    tbb::task_arena(threads).execute([&] {
      PassTeam::run([&](PassTeam& team) {
        for (std::size_t n : {1u, 7u, 64u, 1000u, 4099u, 140000u}) {
          for (std::size_t block : {1u, 3u, 64u, 5000u}) {
            std::vector<int> visits(n, 0);
            team.pass(n, block, [&](std::size_t begin, std::size_t end) {
              EXPECT_EQ(begin % block, 0u);
              EXPECT_EQ(end, std::min(n, begin + block));
              for (std::size_t i = begin; i < end; ++i) ++visits[i];
            });
            for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(visits[i], 1) << threads << " threads, n " << n << ", item " << i;
          }
        }
      });
    });
  }
}

// A sequence of passes that each read what the last one wrote (a relaxation along a line,
// then a sum per block added in block order) gives the same bits at any thread count.
TEST(PassTeam, GivesTheSameBitsAtAnyThreadCount) {
  constexpr std::size_t kItems = 10'000, kBlock = 256;
  const auto run = [&](int threads) {
    std::vector<double> a(kItems), b(kItems);
    for (std::size_t i = 0; i < kItems; ++i) a[i] = static_cast<double>((i * 7919) % 1000) / 7.0;
    std::vector<double> partial((kItems + kBlock - 1) / kBlock);
    double total = 0.0;
    tbb::task_arena(threads).execute([&] {
      PassTeam::run([&](PassTeam& team) {
        for (int sweep = 0; sweep < 200; ++sweep) {
          team.pass(kItems, kBlock, [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
              b[i] = 0.25 * (i > 0 ? a[i - 1] : 0.0) + 0.5 * a[i] + 0.25 * (i + 1 < kItems ? a[i + 1] : 0.0);
            }
          });
          team.pass(kItems, kBlock, [&](std::size_t begin, std::size_t end) {
            double sum = 0.0;
            for (std::size_t i = begin; i < end; ++i) sum += (a[i] = b[i]) * 1.0001;
            partial[begin / kBlock] = sum;
          });
          for (double p : partial) total += p;
        }
      });
    });
    a.push_back(total);
    return a;
  };
  const std::vector<double> serial = run(1);
  for (int threads : {2, 3, 8}) {
    const std::vector<double> parallel = run(threads);
    EXPECT_EQ(0, std::memcmp(parallel.data(), serial.data(), sizeof(double) * serial.size())) << threads << " threads";
  }
}

// While the arena's other thread is held by other work, the team's helper cannot start: the
// thread that runs the sequence does every block itself and the run still ends.
TEST(PassTeam, FinishesWhenTheArenasOtherThreadsAreBusy) {
  tbb::task_arena arena(2);
  arena.execute([&] {
    std::atomic<bool> started{false}, release{false};
    tbb::task_group busy;
    busy.run([&] {
      started.store(true);
      while (!release.load()) std::this_thread::yield();
    });
    while (!started.load()) std::this_thread::yield();  // the worker holds the task now
    std::vector<int> visits(5000, 0);
    PassTeam::run([&](PassTeam& team) {
      for (int pass = 0; pass < 50; ++pass) {
        team.pass(visits.size(), 100, [&](std::size_t begin, std::size_t end) {
          for (std::size_t i = begin; i < end; ++i) ++visits[i];
        });
      }
    });
    release.store(true);
    busy.wait();
    for (int v : visits) ASSERT_EQ(v, 50);
  });
}

}  // namespace
}  // namespace plume
