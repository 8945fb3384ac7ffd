#pragma once
/// @file
/// A rigid body segment: the unit every body model in manikin is built of.

#include <optional>
#include <string>
#include <string_view>

namespace manikin::body {

/// A rigid segment between its proximal and distal joints (or landmarks).
struct Segment {
  std::string name;  ///< Identifier, e.g. "thigh"; not empty.
  double length{};   ///< Proximal-to-distal distance, m (> 0).
  double mass{};     ///< Mass, kg (> 0).
  double com{};      ///< Centre of mass on the proximal-distal line, fraction of length from the proximal
                     ///< end, in [0, 1].
  /// Radius of gyration about the centre of mass for rotation in the plane of motion, fraction of length
  /// (> 0). Empty when the source table does not give one; then inertia() throws.
  std::optional<double> gyration;

  /// Distance of the centre of mass from the proximal end, m.
  double com_distance() const { return com * length; }
  /// Moment of inertia about the centre of mass, kg·m²: mass · (gyration · length)².
  /// Throws InvalidArgument when the segment has no radius of gyration.
  double inertia() const;
  /// Moment of inertia about the proximal end (parallel-axis theorem), kg·m².
  double inertia_proximal() const;
};

/// Throws InvalidArgument naming the field ("segment 'thigh': length is -1; it must be > 0") unless every
/// field is valid. Called by every function that accepts segments.
void validate(const Segment& segment);

/// Throws InvalidArgument ("<what> is empty", "<what> contains the control character \x00") unless `name`
/// is non-empty printable text (control characters would corrupt messages and files).
void check_name(const std::string& name, std::string_view what);

}  // namespace manikin::body
