#pragma once
/// @file
/// Umbrella header: every public room of manikin.
#include "manikin/body/anthropometry.hpp"
#include "manikin/body/segment.hpp"
#include "manikin/core/check.hpp"
#include "manikin/core/error.hpp"
#include "manikin/dynamics/decomposition.hpp"
#include "manikin/dynamics/filter.hpp"
#include "manikin/dynamics/newton_euler.hpp"
#include "manikin/kinematics/markers.hpp"
#include "manikin/kinematics/forward_kinematics.hpp"
#include "manikin/kinematics/jacobian.hpp"
#include "manikin/kinematics/planar_tree.hpp"
#include "manikin/kinematics/trajectory.hpp"
#include "manikin/posture/worker.hpp"
#include "manikin/version.hpp"
