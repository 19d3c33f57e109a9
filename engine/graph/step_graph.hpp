// The oneTBB flow graph of one coupled time step (DESIGN.md §2), built once per run, in one
// place, and fired once per structure step. The coupled run (fsi/coupled_run.hpp) gives the
// nodes' bodies; this file fixes which node waits for which.
//
// Nodes (StepTasks):
//   structure    element assembly (the shell's internal forces, a parallel loop over the
//                elements), the follower pressure, the contact and the explicit update: step n
//   surface      the tire surface's motion at t_n, sampled into the buffer of step n
//   air          the air's sub-steps to t_(n−1), driven by the buffer of step n − 1 (one-way)
//   coupling     two-way: the partitioned iteration of step n (Eq 4.17–4.20): structure and air
//                solved in turn until the interface criteria hold; it ends with the surface
//   microphones  the air's samples of the step recorded at the microphones and the SPL map
//   remesh       the air grid adapted (Eq 4.21–4.25) if one is due
//   output       the structure's step accepted: force and hub samples, the progress line
//
// Edges, one-way (the structure does not wait for the air, so step n of the structure runs
// while the air catches up with step n − 1; the two buffers of the surface alternate):
//   start → structure → surface → output
//   start → air → microphones → remesh
// Edges, two-way (the air's traction enters step n, so nothing overlaps the iteration; the
// output overlaps the recording and the regrid):
//   start → coupling → microphones → remesh
//                    → output
// Writing the result files overlaps nothing: it comes once, after the last step.
//
// A task's exception ends the step: Fire() rethrows it (the graph is reset, the run stops).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace tpn::graph {

enum class Pipeline { kOneWay, kTwoWay };

struct StepTasks {
  std::function<void()> structure;    // one-way
  std::function<void()> surface;      // one-way
  std::function<void()> air;          // one-way
  std::function<void()> coupling;     // two-way
  std::function<void()> microphones;  // both
  std::function<void()> remesh;       // both
  std::function<void()> output;       // both
};

class StepGraph {
 public:
  // Throws core::InputError if a node the pipeline needs has no body.
  StepGraph(Pipeline pipeline, StepTasks tasks);
  StepGraph(const StepGraph&) = delete;
  StepGraph& operator=(const StepGraph&) = delete;
  ~StepGraph();

  // Runs every node once, in the order of the edges, and waits for all of them.
  void Fire();
  [[nodiscard]] long Fired() const { return fired_; }

  // The nodes and edges of a pipeline (from, to), "start" first: the drawing in the README.
  [[nodiscard]] static std::vector<std::pair<std::string, std::string>> Edges(Pipeline pipeline);

 private:
  struct Nodes;
  std::unique_ptr<Nodes> nodes_;
  long fired_ = 0;
};

}  // namespace tpn::graph
