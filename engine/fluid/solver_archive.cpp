// Checkpoints of the air: the grid's axes (grid.hpp) and the solver's state (solver.hpp).
#include <fmt/format.h>

#include "core/error.hpp"
#include "fluid/grid.hpp"
#include "fluid/immersed.hpp"
#include "fluid/solver.hpp"
#include "io/archive.hpp"

namespace tpn::fluid {

void SaveGrid(const Grid& grid, io::ArchiveWriter& out) {
  for (std::size_t a = 0; a < 3; ++a) {
    out.PutDoubles(fmt::format("grid.axis{}.faces_m", a), grid.axes[a].faces_m);
    out.PutBool(fmt::format("grid.axis{}.periodic", a), grid.axes[a].periodic);
  }
}

Grid LoadGrid(io::ArchiveReader& in) {
  std::array<Axis, 3> axes;
  for (std::size_t a = 0; a < 3; ++a) {
    const std::string key = fmt::format("grid.axis{}.faces_m", a);
    std::vector<double> faces = in.GetDoubles(key);
    const bool periodic = in.GetBool(fmt::format("grid.axis{}.periodic", a));
    try {
      axes[a] = MakeAxis(std::move(faces), periodic);
    } catch (const core::InputError& e) {
      in.Fail(key, e.what(), "the faces of a grid axis, strictly increasing");
    }
  }
  return MakeGrid(std::move(axes[0]), std::move(axes[1]), std::move(axes[2]));
}

void SaveBody(const BodySurface& body, const std::string& prefix, io::ArchiveWriter& out) {
  out.PutVectors3(prefix + ".vertices_m", body.vertices_m);
  out.PutVectors3(prefix + ".velocities_m_s", body.velocities_m_s);
  out.PutVectors3(prefix + ".accelerations_m_s2", body.accelerations_m_s2);
  std::vector<std::int64_t> corners;
  for (const auto& t : body.triangles) corners.insert(corners.end(), t.begin(), t.end());
  out.PutInts(prefix + ".triangles", corners);
}

BodySurface LoadBody(const std::string& prefix, io::ArchiveReader& in) {
  BodySurface body;
  body.vertices_m = in.GetVectors3(prefix + ".vertices_m");
  const std::size_t n = body.vertices_m.size();
  for (auto [field, name] : {std::pair{&body.velocities_m_s, ".velocities_m_s"},
                             std::pair{&body.accelerations_m_s2, ".accelerations_m_s2"}}) {
    *field = in.GetVectors3(prefix + name);
    if (!field->empty() && field->size() != n)
      in.Fail(prefix + name, fmt::format("{} entries", field->size()),
              fmt::format("one per vertex ({}) or none", n));
  }
  const std::vector<std::int64_t> corners = in.GetInts(prefix + ".triangles");
  if (corners.size() % 3 != 0)
    in.Fail(prefix + ".triangles", fmt::format("{} corners", corners.size()), "3 per triangle");
  for (std::size_t k = 0; k < corners.size(); k += 3) {
    std::array<int, 3> t{};
    for (std::size_t c = 0; c < 3; ++c) {
      if (corners[k + c] < 0 || corners[k + c] >= static_cast<std::int64_t>(n))
        in.Fail(prefix + ".triangles", fmt::format("vertex {}", corners[k + c]),
                fmt::format("0 to {}", n - 1));
      t[c] = static_cast<int>(corners[k + c]);
    }
    body.triangles.push_back(t);
  }
  return body;
}

void Solver::SaveState(io::ArchiveWriter& out) const {
  out.PutDouble("air.time_s", time_s_);
  out.PutDoubles("air.density_kg_m3", q_.density_kg_m3);
  for (std::size_t c = 0; c < 3; ++c)
    out.PutDoubles(fmt::format("air.momentum{}_kg_m2_s", c), q_.momentum_kg_m2_s[c]);
}

void Solver::LoadState(io::ArchiveReader& in) {
  const std::size_t n = grid_.PaddedSize();
  time_s_ = in.GetDouble("air.time_s");
  q_.density_kg_m3 = in.GetDoubles("air.density_kg_m3", n);
  for (std::size_t c = 0; c < 3; ++c)
    q_.momentum_kg_m2_s[c] = in.GetDoubles(fmt::format("air.momentum{}_kg_m2_s", c), n);
  steps_since_backup_ = kBackupInterval;  // the next step copies the loaded state
}

}  // namespace tpn::fluid
