#include "graph/step_graph.hpp"

#include <oneapi/tbb/flow_graph.h>

#include <map>

#include "core/error.hpp"

namespace tpn::graph {

namespace flow = oneapi::tbb::flow;

struct StepGraph::Nodes {
  flow::graph g;
  flow::broadcast_node<flow::continue_msg> start{g};
  std::map<std::string, std::unique_ptr<flow::continue_node<flow::continue_msg>>> by_name;
};

std::vector<std::pair<std::string, std::string>> StepGraph::Edges(Pipeline pipeline) {
  if (pipeline == Pipeline::kOneWay)
    return {{"start", "structure"}, {"structure", "surface"}, {"surface", "output"},
            {"start", "air"},       {"air", "microphones"},   {"microphones", "remesh"}};
  return {{"start", "coupling"},
          {"coupling", "microphones"},
          {"microphones", "remesh"},
          {"coupling", "output"}};
}

StepGraph::StepGraph(Pipeline pipeline, StepTasks tasks) : nodes_(std::make_unique<Nodes>()) {
  const std::map<std::string, std::function<void()>> bodies = {
      {"structure", tasks.structure}, {"surface", tasks.surface},         {"air", tasks.air},
      {"coupling", tasks.coupling},   {"microphones", tasks.microphones}, {"remesh", tasks.remesh},
      {"output", tasks.output}};
  const auto node = [&](const std::string& name) -> flow::sender<flow::continue_msg>& {
    if (name == "start") return nodes_->start;
    auto& slot = nodes_->by_name[name];
    if (!slot) {
      const std::function<void()>& body = bodies.at(name);
      if (!body) {
        core::InputErrorInfo info;
        info.problem = "step graph: the node '" + name + "' has no task";
        throw core::InputError(info);
      }
      slot = std::make_unique<flow::continue_node<flow::continue_msg>>(
          nodes_->g, [body](const flow::continue_msg&) {
            body();
            return flow::continue_msg();
          });
    }
    return *slot;
  };
  for (const auto& [from, to] : Edges(pipeline)) {
    flow::sender<flow::continue_msg>& sender = node(from);
    node(to);  // created before it is linked to
    flow::make_edge(sender, *nodes_->by_name.at(to));
  }
}

StepGraph::~StepGraph() = default;

void StepGraph::Fire() {
  nodes_->start.try_put(flow::continue_msg());
  try {
    nodes_->g.wait_for_all();
  } catch (...) {
    nodes_->g.reset();
    throw;
  }
  ++fired_;
}

}  // namespace tpn::graph
