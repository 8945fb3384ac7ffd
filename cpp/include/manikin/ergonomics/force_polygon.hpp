#pragma once
/// @file
/// The force polygon of a held posture (Kerk 1992's force-capability polygon) as geometry: the convex set of
/// the forces F (N, (2,): x forward, y up) that meet every limit a_i + g_i · F ≥ 0, each limit a half-plane
/// (the worker's statics are linear in the hand loads, so every strength, balance and friction limit is one).
/// The Python room builds the limits (manikin.ergonomics.force_polygon) and names the edges.

#include <Eigen/Core>
#include <vector>

namespace manikin::ergonomics {

/// The vertices and the limit along each edge of the intersection of half-planes.
struct HalfPlanePolygon {
  Eigen::Matrix<double, Eigen::Dynamic, 2> vertices;  ///< N, counter-clockwise about their centroid
  std::vector<int> edge_limits;  ///< per vertex k: the row of the limit along the edge from k to k + 1
};

/// The intersection of the half-planes a_i + g_i · F ≥ 0 (rows i of `a` (n) and `g` (n × 2), unit normals g_i
/// so that a_i + g_i · F is the distance inside, N): every pairwise intersection of two boundary lines that
/// meets all limits within `tolerance` (N), rounded to 1e-9 N and taken once, in counter-clockwise order
/// about their centroid; along each edge the limit with the least slack at its midpoint. Empty when no force
/// meets every limit. The set must be bounded (the caller adds a clip box); lines closer to parallel than
/// |det| < 1e-12 are not intersected. O(n³); allocates its output. Throws InvalidArgument for mismatched
/// sizes or non-finite entries.
HalfPlanePolygon half_plane_polygon(const Eigen::Ref<const Eigen::VectorXd>& a,
                                    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 2>>& g,
                                    double tolerance);

}  // namespace manikin::ergonomics
