#include "manikin/kinematics/planar_tree.hpp"

#include <set>

#include "manikin/core/check.hpp"

namespace manikin::kinematics {

PlanarTree::PlanarTree(std::vector<body::Segment> segments, std::vector<int> parents,
                       const Eigen::Vector2d& base, std::vector<double> attach)
    : segments_(std::move(segments)), parents_(std::move(parents)), attach_(std::move(attach)), base_(base) {
  const std::size_t n = segments_.size();
  if (n == 0) throw InvalidArgument("segments is empty; a planar tree needs at least one segment");
  if (parents_.size() != n)
    throw InvalidArgument("parents has " + std::to_string(parents_.size()) + " entries for " +
                          std::to_string(n) + " segments");
  if (attach_.empty()) attach_.assign(n, 1.0);
  if (attach_.size() != n)
    throw InvalidArgument("attach has " + std::to_string(attach_.size()) + " entries for " +
                          std::to_string(n) + " segments");
  check_finite(base_.x(), "base[0]");
  check_finite(base_.y(), "base[1]");
  std::set<std::string> names;
  lengths_.resize(static_cast<Index>(n));
  masses_.resize(static_cast<Index>(n));
  com_.resize(static_cast<Index>(n));
  paths_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    body::validate(segments_[i]);
    if (!names.insert(segments_[i].name).second)
      throw InvalidArgument("segment name '" + segments_[i].name + "' appears twice; names must be unique");
    const int p = parents_[i];
    if (p < -1 || p >= static_cast<int>(i))
      throw InvalidArgument("parents[" + std::to_string(i) + "] is " + std::to_string(p) +
                            "; it must be -1 (the base) or the index of an earlier segment (0.." +
                            std::to_string(static_cast<long>(i) - 1) + ")");
    check_in_range(attach_[i], 0.0, 1.0, "attach[" + std::to_string(i) + "]");
    if (p == -1) attach_[i] = 1.0;  // unused for roots; normalised so that equal trees compare equal
    if (p != static_cast<int>(i) - 1) is_chain_ = false;
    const auto ii = static_cast<Index>(i);
    lengths_[ii] = segments_[i].length;
    masses_[ii] = segments_[i].mass;
    com_[ii] = segments_[i].com;
    if (p >= 0) paths_[i] = paths_[static_cast<std::size_t>(p)];
    paths_[i].push_back(ii);
  }
  total_mass_ = masses_.sum();
}

PlanarTree PlanarTree::chain(std::vector<body::Segment> segments, const Eigen::Vector2d& base) {
  std::vector<int> parents(segments.size());
  for (std::size_t i = 0; i < parents.size(); ++i) parents[i] = static_cast<int>(i) - 1;
  return PlanarTree(std::move(segments), std::move(parents), base);
}

Index PlanarTree::index(std::string_view name) const {
  for (std::size_t i = 0; i < segments_.size(); ++i)
    if (segments_[i].name == name) return static_cast<Index>(i);
  std::string known;
  for (const auto& s : segments_) known += (known.empty() ? "" : ", ") + s.name;
  throw InvalidArgument("no segment named '" + std::string(name) + "'; the segments are: " + known);
}

void PlanarTree::check_segment_vector(const Eigen::Ref<const Eigen::VectorXd>& v,
                                      std::string_view name) const {
  if (v.size() != size())
    throw InvalidArgument(std::string(name) + " has " + std::to_string(v.size()) + " entries; the tree has " +
                          std::to_string(size()) + " segments");
  for (Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw InvalidArgument(std::string(name) + "[" + std::to_string(i) + "] is " + format_number(v[i]) +
                            "; it must be finite");
}

PlanarTreeData::PlanarTreeData(const PlanarTree& model) {
  const Index n = model.size();
  for (Eigen::Matrix2Xd* m : {&axis, &normal, &proximal, &distal, &com, &proximal_velocity, &distal_velocity,
                              &com_velocity, &proximal_acceleration, &distal_acceleration, &com_acceleration})
    m->setZero(2, n);
  com_total.setZero();
  com_total_velocity.setZero();
  com_total_acceleration.setZero();
}

}  // namespace manikin::kinematics
