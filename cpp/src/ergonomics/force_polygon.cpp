#include "manikin/ergonomics/force_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "manikin/core/check.hpp"
#include "manikin/core/error.hpp"

namespace manikin::ergonomics {

HalfPlanePolygon half_plane_polygon(const Eigen::Ref<const Eigen::VectorXd>& a,
                                    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 2>>& g,
                                    double tolerance) {
  const Eigen::Index n = a.size();
  if (g.rows() != n)
    throw InvalidArgument("g has " + std::to_string(g.rows()) + " rows; expected " + std::to_string(n) +
                          " (one per limit of a)");
  check_all_finite(a, "a");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!std::isfinite(g(i, 0)) || !std::isfinite(g(i, 1)))
      throw InvalidArgument("g[" + std::to_string(i) + "] is not finite");
  check_finite(tolerance, "tolerance");
  if (tolerance < 0) throw InvalidArgument("tolerance is " + format_number(tolerance) + "; it must be >= 0");

  // every pairwise intersection of two boundary lines that meets all limits, rounded to 1e-9 N
  std::vector<Eigen::Vector2d> points;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const double det = g(i, 0) * g(j, 1) - g(i, 1) * g(j, 0);
      if (std::abs(det) < 1e-12) continue;
      // g_i · f = −a_i, g_j · f = −a_j
      const Eigen::Vector2d f((-a[i] * g(j, 1) + a[j] * g(i, 1)) / det,
                              (-a[j] * g(i, 0) + a[i] * g(j, 0)) / det);
      if (((a + g * f).array() >= -tolerance).all())
        points.emplace_back(std::nearbyint(f.x() * 1e9) / 1e9, std::nearbyint(f.y() * 1e9) / 1e9);
    }
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());

  HalfPlanePolygon out;
  const auto k = static_cast<Eigen::Index>(points.size());
  out.vertices.resize(k, 2);
  if (k == 0) return out;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& p : points) centre += p;
  centre /= static_cast<double>(k);
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) {
    return std::atan2(points[p].y() - centre.y(), points[p].x() - centre.x()) <
           std::atan2(points[q].y() - centre.y(), points[q].x() - centre.x());
  });
  for (Eigen::Index v = 0; v < k; ++v)
    out.vertices.row(v) = points[order[static_cast<std::size_t>(v)]].transpose();
  out.edge_limits.resize(static_cast<std::size_t>(k));
  for (Eigen::Index v = 0; v < k; ++v) {
    const Eigen::Vector2d mid = 0.5 * (out.vertices.row(v) + out.vertices.row((v + 1) % k)).transpose();
    Eigen::Index least = 0;
    (a + g * mid).minCoeff(&least);
    out.edge_limits[static_cast<std::size_t>(v)] = static_cast<int>(least);
  }
  return out;
}

}  // namespace manikin::ergonomics
