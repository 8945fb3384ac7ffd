#pragma once
/// @file
/// The planar rigid-segment tree: the one body representation of manikin's sagittal models.
///
/// Frame and conventions: x forward, y up (metres). Segment i has an absolute angle theta_i (rad),
/// counter-clockwise from +x, of the vector from its proximal to its distal joint. Its proximal joint is
/// the base point when parent(i) == -1, else the point at fraction attach(i) along its parent (1: the
/// parent's distal joint). A chain is the tree with parent(i) == i - 1.
///
/// Following Pinocchio, PlanarTree holds what does not change (segments, topology, base); PlanarTreeData
/// holds the per-evaluation results, so that threaded callers share one model and own one data each.

#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "manikin/body/segment.hpp"

namespace manikin::kinematics {

using Eigen::Index;

/// Immutable planar tree of rigid segments.
class PlanarTree {
 public:
  /// @param segments  the segments, validated (see body::validate); names must be unique
  /// @param parents   parent index of each segment, -1 for a segment attached to the base; every parent
  ///                  must come before its children (parents[i] < i)
  /// @param base      the base point, m
  /// @param attach    for each segment, the fraction of its parent's length at which its proximal joint
  ///                  sits, in [0, 1]; empty: 1 (the parent's distal joint) for all. Ignored for roots.
  PlanarTree(std::vector<body::Segment> segments, std::vector<int> parents,
             const Eigen::Vector2d& base = Eigen::Vector2d::Zero(), std::vector<double> attach = {});

  /// A serial chain: segment 0 at the base, segment i attached to the distal joint of segment i - 1.
  static PlanarTree chain(std::vector<body::Segment> segments,
                          const Eigen::Vector2d& base = Eigen::Vector2d::Zero());

  Index size() const { return static_cast<Index>(segments_.size()); }
  const std::vector<body::Segment>& segments() const { return segments_; }
  const body::Segment& segment(Index i) const { return segments_.at(static_cast<std::size_t>(i)); }
  /// Index of the segment called `name`; throws InvalidArgument when there is none.
  Index index(std::string_view name) const;
  int parent(Index i) const { return parents_.at(static_cast<std::size_t>(i)); }
  double attach(Index i) const { return attach_.at(static_cast<std::size_t>(i)); }
  const Eigen::Vector2d& base() const { return base_; }
  /// Segment lengths (m), masses (kg) and COM fractions of length from the proximal joint.
  const Eigen::VectorXd& lengths() const { return lengths_; }
  const Eigen::VectorXd& masses() const { return masses_; }
  const Eigen::VectorXd& com_fractions() const { return com_; }
  double total_mass() const { return total_mass_; }
  /// True when parent(i) == i - 1 for every i.
  bool is_chain() const { return is_chain_; }
  /// Segments from the root down to i, i included.
  const std::vector<Index>& path(Index i) const { return paths_.at(static_cast<std::size_t>(i)); }

  /// Throws InvalidArgument unless `theta` (or another per-segment vector called `name`) has size() finite
  /// entries.
  void check_segment_vector(const Eigen::Ref<const Eigen::VectorXd>& v, std::string_view name) const;

 private:
  std::vector<body::Segment> segments_;
  std::vector<int> parents_;
  std::vector<double> attach_;
  Eigen::Vector2d base_;
  Eigen::VectorXd lengths_, masses_, com_;
  double total_mass_ = 0.0;
  bool is_chain_ = true;
  std::vector<std::vector<Index>> paths_;
};

/// Motion of the base point, m/s and m/s² (zero for a fixed base).
struct BaseMotion {
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();
};

/// Results of forward_kinematics for one posture, each column a segment (2 × N); m, m/s, m/s².
struct PlanarTreeData {
  explicit PlanarTreeData(const PlanarTree& model);

  Eigen::Matrix2Xd axis;      ///< unit vector proximal→distal of each segment, (cos θ, sin θ)
  Eigen::Matrix2Xd normal;    ///< axis turned +90°, (−sin θ, cos θ)
  Eigen::Matrix2Xd proximal;  ///< proximal joint positions
  Eigen::Matrix2Xd distal;    ///< distal joint positions
  Eigen::Matrix2Xd com;       ///< segment COM positions
  Eigen::Vector2d com_total;  ///< whole-tree COM (mass-weighted)
  Eigen::Matrix2Xd proximal_velocity, distal_velocity, com_velocity;
  Eigen::Vector2d com_total_velocity;
  Eigen::Matrix2Xd proximal_acceleration, distal_acceleration, com_acceleration;
  Eigen::Vector2d com_total_acceleration;
};

}  // namespace manikin::kinematics
