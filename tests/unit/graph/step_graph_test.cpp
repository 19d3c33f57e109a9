// The step graph runs every node once per firing, after the nodes its edges name.
#include <gtest/gtest.h>

#include <oneapi/tbb/global_control.h>

#include <atomic>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "graph/step_graph.hpp"

namespace tpn::graph {
namespace {

// Records the order in which the nodes ran.
struct Log {
  std::mutex mutex;
  std::vector<std::string> order;
  std::function<void()> Task(const std::string& name) {
    return [this, name] {
      const std::lock_guard lock(mutex);
      order.push_back(name);
    };
  }
};

StepTasks AllTasks(Log& log) {
  StepTasks t;
  t.structure = log.Task("structure");
  t.surface = log.Task("surface");
  t.air = log.Task("air");
  t.coupling = log.Task("coupling");
  t.microphones = log.Task("microphones");
  t.remesh = log.Task("remesh");
  t.output = log.Task("output");
  return t;
}

void ExpectOrderFollowsTheEdges(Pipeline pipeline, int expected_nodes) {
  for (const int threads : {1, 2}) {
    const oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism,
                                            static_cast<std::size_t>(threads));
    Log log;
    StepGraph graph(pipeline, AllTasks(log));
    for (int firing = 0; firing < 20; ++firing) {
      log.order.clear();
      graph.Fire();
      ASSERT_EQ(static_cast<int>(log.order.size()), expected_nodes);
      std::map<std::string, int> position;
      for (int i = 0; i < expected_nodes; ++i) position[log.order[static_cast<std::size_t>(i)]] = i;
      ASSERT_EQ(static_cast<int>(position.size()), expected_nodes) << "a node ran twice";
      for (const auto& [from, to] : StepGraph::Edges(pipeline)) {
        if (from == "start") continue;
        EXPECT_LT(position.at(from), position.at(to)) << from << " → " << to;
      }
    }
    EXPECT_EQ(graph.Fired(), 20);
  }
}

TEST(StepGraph, OneWayRunsEachNodeOnceAfterItsPredecessors) {
  ExpectOrderFollowsTheEdges(Pipeline::kOneWay, 6);
}

TEST(StepGraph, TwoWayRunsEachNodeOnceAfterItsPredecessors) {
  ExpectOrderFollowsTheEdges(Pipeline::kTwoWay, 4);
}

TEST(StepGraph, OneWayLetsTheStructureAndTheAirRunAtTheSameTime) {
  // With two threads the structure's node and the air's node of one firing overlap: each waits
  // (bounded) for the other to start.
  const oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 2);
  std::atomic<int> started{0};
  std::atomic<bool> overlapped{false};
  const auto meet = [&] {
    ++started;
    for (int i = 0; i < 2000000 && started.load() < 2; ++i) std::this_thread::yield();
    if (started.load() >= 2) overlapped = true;
  };
  StepTasks t;
  t.structure = meet;
  t.air = meet;
  t.surface = t.microphones = t.remesh = t.output = [] {};
  StepGraph graph(Pipeline::kOneWay, t);
  graph.Fire();
  EXPECT_TRUE(overlapped.load());
}

TEST(StepGraph, AMissingTaskIsAnInputError) {
  Log log;
  StepTasks t = AllTasks(log);
  t.coupling = nullptr;
  EXPECT_NO_THROW(StepGraph(Pipeline::kOneWay, t));
  EXPECT_THROW(StepGraph(Pipeline::kTwoWay, t), core::InputError);
}

TEST(StepGraph, ATaskThrowingEndsTheFiringWithItsException) {
  Log log;
  StepTasks t = AllTasks(log);
  int calls = 0;
  t.air = [&calls] {
    if (++calls == 2) throw std::runtime_error("air failed");
  };
  StepGraph graph(Pipeline::kOneWay, t);
  graph.Fire();
  EXPECT_THROW(graph.Fire(), std::runtime_error);
  EXPECT_EQ(graph.Fired(), 1);
  log.order.clear();
  graph.Fire();  // reset after the failure: usable again
  EXPECT_EQ(log.order.size(), 5U);
}

}  // namespace
}  // namespace tpn::graph
