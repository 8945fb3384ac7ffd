#pragma once
/// @file
/// How a result field is tabulated: the layout tag of the field lists (for_each_*_field) that declare each
/// result's fields once, with their meaning and units. The bindings, the result tables and the study tables
/// read the lists; this says how a field becomes columns of a table with one row per result.

namespace manikin {

enum class FieldLayout {
  value,          ///< bool, int, double or string: one column, the field's name
  point,          ///< (2,) position or force: columns <name>_x, <name>_y
  per_joint,      ///< (12,) by worker joint (worker_joint_names): columns <joint>_<name>
  segment_angle,  ///< (10,) absolute worker segment angles, rad: columns <segment>_deg, in degrees
  per_term,       ///< the objective terms' values: columns term_<name> (names from term_names)
  array           ///< other arrays (x, term_names, force, proximal, distal): not tabulated
};

}  // namespace manikin
