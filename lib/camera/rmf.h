#pragma once
// The continuous part of §5.2: cubic Hermite position segments between two
// selected views, and camera orientations between them by
// rotation-minimising frames (RMF), computed with the double reflection
// method of Wang, Jüttler, Zheng and Liu (2008).
//
// Units and frames: positions in metres (world), times in seconds, the
// segment parameter tau in [0, 1] maps linearly to the segment's time span.
// Rotations are camera-to-world.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace ts {

// p(tau) = h00 p0 + h10 T m0 + h01 p1 + h11 T m1 with the cubic Hermite
// basis h.. and T = duration: m0, m1 are velocities (m/s) at the ends.
struct HermiteSegment {
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), p1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d m0 = Eigen::Vector3d::Zero(), m1 = Eigen::Vector3d::Zero();
  double duration = 1.0;  // seconds (> 0)

  Eigen::Vector3d position(double tau) const;  // metres
  Eigen::Vector3d velocity(double tau) const;  // m/s (d/dt, not d/dtau)
};

// Rotation-minimising frames by double reflection. points[i] are curve
// points, tangents[i] the curve's unit tangents there (i = 0..n-1, n >= 1)
// and first_reference a unit vector normal to tangents[0]. Returns the
// reference vectors r_i (unit, normal to tangents[i]), r_0 =
// first_reference: r_{i+1} is r_i reflected in the bisecting plane of
// x_i, x_{i+1}, then in the plane that maps the reflected tangent onto
// tangents[i+1]. A reflection whose vector is (numerically) zero is
// skipped, so repeated points and equal tangents are harmless.
std::vector<Eigen::Vector3d> rotation_minimising_frames(
    const std::vector<Eigen::Vector3d>& points,
    const std::vector<Eigen::Vector3d>& tangents,
    const Eigen::Vector3d& first_reference);

// Camera orientations between the selected views `start` (tau = 0) and
// `end` (tau = 1) at the parameters `taus` (each in [0, 1]), by a
// rotation-minimising frame with the two views as boundary conditions
// (Wang et al. 2008, section 6): the optical axis f(tau) runs along the
// great circle from start's to end's (constant angular rate); the frame
// (f, r, f x r), r starting as start's y axis, is carried along f(tau) by
// double reflection (f taken as the tangent of the curve x(tau) = integral
// of f, `steps` equal sub-steps, then one more step to each tau), so it
// never twists about the optical axis on the way; the twist phi about the
// optical axis left between the carried frame and `end` at tau = 1 is
// added linearly, R(tau) = Q(tau) start Rz(tau phi), Q(tau) the carrying
// rotation from 0 to tau. R(0) = start, R(1) = end; equal views give a
// constant orientation. Opposite optical axes (no unique great circle)
// give the geodesic slerp of the rotations.
std::vector<Eigen::Quaterniond> rmf_orientations(
    const Eigen::Quaterniond& start, const Eigen::Quaterniond& end,
    const std::vector<double>& taus, int steps = 32);

}  // namespace ts
