#pragma once
// The kick phase's path of the foot's contact point: the two cubics (9)–(10) of §III-C,
// q1 from p_Rc,0 to p_Rc,k over [0, t_k] and q2 from p_Rc,k to p_Rc,f over [0, t_f], whose
// coefficients solve the 8×8 system (11)–(18) once per axis.
//
// Clock: q2's time restarts at 0 at contact, as (15)–(17) write q2(0), q2′(0), q2″(0) for the
// contact. So (13)–(14), q2(t_f) = p_Rc,f and q2′(t_f) = 0, are at t_f after contact, and the
// whole kick lasts t_k + t_f. Positions in {R}, m; times in s.

#include <Eigen/Core>
#include <string>
#include <string_view>

namespace naokick::kick {

/// Rows a_0 … a_3 (powers of t), columns x, y, z: q(t) = Σ row_i · t^i.
using CubicCoefficients = Eigen::Matrix<double, 4, 3>;

struct CubicSegments {
  CubicCoefficients q1 = CubicCoefficients::Zero();  // a10 … a13
  CubicCoefficients q2 = CubicCoefficients::Zero();  // a20 … a23
  double toContactS = 0.0;                           // t_k
  double afterContactS = 0.0;                        // t_f
  double durationS() const { return toContactS + afterContactS; }
};

enum class SegmentsReason { Ok, InvalidInput, Singular };
std::string_view reasonName(SegmentsReason r);

struct [[nodiscard]] CubicSegmentsResult {
  CubicSegments segments;
  SegmentsReason reason = SegmentsReason::InvalidInput;
  std::string message;
  [[nodiscard]] bool ok() const { return reason == SegmentsReason::Ok; }
};

/// The matrix A of (18) for the unknowns [a10 a11 a12 a13 a20 a21 a22 a23] and the right-hand
/// side [q1(0) 0 q2(t_f) 0 0 0 0 q1(t_k)]. Rows: (11) q1(0); (12) q1′(0); (13) q2(t_f);
/// (14) q2′(t_f); (16) q1′(t_k) − q2′(0); (17) q1″(t_k) − q2″(0); (15) q1(t_k) − q2(0);
/// (15) q1(t_k) = p_Rc,k. Real-time safe.
Eigen::Matrix<double, 8, 8> segmentSystemMatrix(double toContactS, double afterContactS);

/// Solves (18) for x, y and z at once (one 8×8 matrix, three right-hand sides) with a
/// full-pivoting LU. t_k and t_f must be positive and finite. Not real-time safe on failure
/// (the text allocates).
[[nodiscard]] CubicSegmentsResult solveCubicSegments(const Eigen::Vector3d& startInRobotM,
                                                     const Eigen::Vector3d& contactInRobotM,
                                                     const Eigen::Vector3d& endInRobotM,
                                                     double toContactS, double afterContactS);

/// The contact point's position, velocity and acceleration at kick time t ∈ [0, t_k + t_f]
/// (clamped outside): q1(t) before contact, q2(t − t_k) from contact on. Real-time safe.
Eigen::Vector3d positionAt(const CubicSegments& s, double tS);
Eigen::Vector3d velocityAt(const CubicSegments& s, double tS);
Eigen::Vector3d accelerationAt(const CubicSegments& s, double tS);

/// |q1′(t_k)|: the foot's speed as it meets the ball, m/s. Real-time safe.
double contactSpeed(const CubicSegments& s);

}  // namespace naokick::kick
