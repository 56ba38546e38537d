#include "runtime/body/weight_smoothing.h"

#include <algorithm>
#include <map>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

namespace avatara::body {

SkinWeights diffuseWeights(const SkinWeights& weights, std::span<const geometry::Triangle> triangles,
                           std::size_t vertexCount, float steps) {
  if (steps <= 0.0f || vertexCount == 0) return weights;
  using Sparse = Eigen::SparseMatrix<double>;
  const auto n = Eigen::Index(vertexCount);

  // (I + t·L) with L = D − A over the edges of the triangles.
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<double> degree(vertexCount, 0.0);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(triangles.size() * 3);
  for (const auto& t : triangles)
    for (int e = 0; e < 3; ++e) {
      std::uint32_t a = t[std::size_t(e)], b = t[std::size_t((e + 1) % 3)];
      if (a > b) std::swap(a, b);
      edges.emplace_back(a, b);
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (const auto& [a, b] : edges) {
    entries.emplace_back(Eigen::Index(a), Eigen::Index(b), -double(steps));
    entries.emplace_back(Eigen::Index(b), Eigen::Index(a), -double(steps));
    degree[a] += steps;
    degree[b] += steps;
  }
  for (std::size_t v = 0; v < vertexCount; ++v) entries.emplace_back(Eigen::Index(v), Eigen::Index(v), 1.0 + degree[v]);
  Sparse system(n, n);
  system.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Sparse> solver(system);
  if (solver.info() != Eigen::Success) return weights;

  // One column per joint that has any weight.
  std::map<std::uint16_t, Eigen::Index> column;
  for (const auto& batch : weights.batches)
    for (std::uint16_t j : batch.joints) column.emplace(j, Eigen::Index(column.size()));
  Eigen::MatrixXd field = Eigen::MatrixXd::Zero(n, Eigen::Index(column.size()));
  for (std::size_t k = 0; k < weights.batches.size(); ++k) {
    const auto& batch = weights.batches[k];
    for (std::size_t i = 0; i < batch.vertices.size(); ++i)
      for (std::size_t c = 0; c <= k; ++c)
        field(Eigen::Index(batch.vertices[i]), column[batch.joints[i * (k + 1) + c]]) += batch.weights[i * (k + 1) + c];
  }
  const Eigen::MatrixXd smooth = solver.solve(field);
  if (solver.info() != Eigen::Success) return weights;

  std::vector<VertexInfluences> influences(vertexCount);
  std::vector<Influence> row;
  for (std::size_t v = 0; v < vertexCount; ++v) {
    row.clear();
    for (const auto& [joint, c] : column)
      if (smooth(Eigen::Index(v), c) > 1e-4) row.push_back({joint, float(smooth(Eigen::Index(v), c))});
    std::partial_sort(row.begin(), row.begin() + std::ptrdiff_t(std::min<std::size_t>(row.size(), kMaxInfluences)), row.end(),
                      [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
    for (std::size_t k = 0; k < row.size() && k < std::size_t(kMaxInfluences); ++k) influences[v][k] = row[k];
  }
  return SkinWeights::fromInfluences(influences);
}

}  // namespace avatara::body
