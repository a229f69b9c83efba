// core/so3.hpp, the oracle of every SO(3) check: skew/vee (3.77), Rodrigues' exp, so3_defect, against
// Eigen's independent AngleAxis/Quaternion, closed forms and the group's identities.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>

#include "swarmsim/core/so3.hpp"
#include "test_rng.hpp"

using namespace swarmsim;
using swarmsim::test::Rng;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-14;  // a few ulps of entries of magnitude <= 1 after ~10 flops

double max_abs(const Mat3& M) { return M.cwiseAbs().maxCoeff(); }

// The same rotation from Eigen (no so3.hpp code): angle |phi| about phi / |phi|.
Mat3 angle_axis(const Vec3& phi) {
  const double th = phi.norm();
  return th == 0.0 ? Mat3::Identity() : Mat3(Eigen::AngleAxisd(th, phi / th).toRotationMatrix());
}

}  // namespace

TEST_CASE("skew(a) b = a x b, skew is antisymmetric, and vee inverts it", "[core][so3]") {
  Rng rng(31);
  for (int k = 0; k < 200; ++k) {
    const Vec3 a = rng.vec(-10.0, 10.0), b = rng.vec(-10.0, 10.0);
    const Mat3 S = skew(a);
    CHECK((S * b - a.cross(b)).norm() <= 1e-13 * (1.0 + a.norm() * b.norm()));
    CHECK(S.transpose() == -S);  // exactly: the entries are +-a_i and 0
    CHECK(S.diagonal() == Vec3::Zero());
    CHECK(vee(S) == a);  // 0.5 (a_i - (-a_i)) is exact in binary floating point
    // vee keeps only the antisymmetric part: skew(vee(M)) = (M - M^T) / 2 for any M.
    Mat3 M;
    M << rng.vec(-5.0, 5.0), rng.vec(-5.0, 5.0), rng.vec(-5.0, 5.0);
    CHECK(max_abs(skew(vee(M)) - 0.5 * (M - M.transpose())) <= 1e-15 * 10.0);
    CHECK(vee(M + M.transpose()).norm() <= 1e-14);  // a symmetric matrix has vee = 0
  }
}

TEST_CASE("exp_so3 lands in SO(3): R^T R = I and det R = +1", "[core][so3]") {
  Rng rng(32);
  for (int k = 0; k < 500; ++k) {
    const Vec3 phi = rng.unit() * rng.uniform(0.0, 4.0 * kPi);  // beyond one turn too
    const Mat3 R = exp_so3(phi);
    CHECK(max_abs(R.transpose() * R - Mat3::Identity()) <= 1e-14);
    CHECK(std::abs(R.determinant() - 1.0) <= 1e-14);
    // so3_defect is exactly this maximum.
    CHECK(so3_defect(R) == std::max(max_abs(R.transpose() * R - Mat3::Identity()), std::abs(R.determinant() - 1.0)));
  }
}

TEST_CASE("exp_so3 equals Eigen's angle-axis rotation and fixes its axis", "[core][so3]") {
  Rng rng(33);
  for (int k = 0; k < 500; ++k) {
    const Vec3 phi = rng.unit() * rng.uniform(1e-8, 4.0 * kPi);
    const Mat3 R = exp_so3(phi);
    CHECK(max_abs(R - angle_axis(phi)) <= 1e-13);
    CHECK((R * phi - phi).norm() <= 1e-13 * phi.norm());  // the axis is an eigenvector of eigenvalue 1
    CHECK(R.trace() == Approx(1.0 + 2.0 * std::cos(phi.norm())).margin(1e-13));  // tr R = 1 + 2 cos th
  }
}

TEST_CASE("exp_so3 closed forms: quarter turns, half turn, full turn", "[core][so3]") {
  const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
  // pi/2 about z maps x to y and y to -x (right hand), z stays.
  const Mat3 Rz = exp_so3(0.5 * kPi * z);
  CHECK((Rz * x - y).norm() <= kTol);
  CHECK((Rz * y + x).norm() <= kTol);
  CHECK((Rz * z - z).norm() == 0.0);
  // pi/2 about x maps y to z; pi/2 about y maps z to x.
  CHECK((exp_so3(0.5 * kPi * x) * y - z).norm() <= kTol);
  CHECK((exp_so3(0.5 * kPi * y) * z - x).norm() <= kTol);
  // Rx(a) = [1 0 0; 0 c -s; 0 s c].
  const double a = 0.7;
  Mat3 Rx;
  Rx << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  CHECK(max_abs(exp_so3(a * x) - Rx) <= kTol);
  // A half turn about n is 2 n n^T - I; a full turn is I.
  const Vec3 n = Vec3(1.0, -2.0, 2.0) / 3.0;
  CHECK(max_abs(exp_so3(kPi * n) - (2.0 * n * n.transpose() - Mat3::Identity())) <= kTol);
  CHECK(max_abs(exp_so3(2.0 * kPi * n) - Mat3::Identity()) <= kTol);
  CHECK(exp_so3(Vec3::Zero()) == Mat3::Identity());
}

TEST_CASE("exp_so3 is a one-parameter group: exp(a phi) exp(b phi) = exp((a + b) phi), exp(-phi) = exp(phi)^T",
          "[core][so3]") {
  Rng rng(34);
  for (int k = 0; k < 200; ++k) {
    const Vec3 phi = rng.vec(-2.0, 2.0);
    const double a = rng.uniform(-3.0, 3.0), b = rng.uniform(-3.0, 3.0);
    CHECK(max_abs(exp_so3(a * phi) * exp_so3(b * phi) - exp_so3((a + b) * phi)) <= 1e-13);
    CHECK(max_abs(exp_so3(-phi) - exp_so3(phi).transpose()) <= kTol);
    // Conjugation: Q exp(phi) Q^T = exp(Q phi) for a rotation Q.
    const Mat3 Q = rng.rotation().toRotationMatrix();
    CHECK(max_abs(Q * exp_so3(phi) * Q.transpose() - exp_so3(Q * phi)) <= 1e-13);
  }
}

TEST_CASE("d/dt exp_so3(t w) = exp_so3(t w) skew(w) (central difference)", "[core][so3]") {
  Rng rng(35);
  for (int k = 0; k < 50; ++k) {
    const Vec3 w = rng.vec(-3.0, 3.0);
    const double t = rng.uniform(-1.0, 1.0), h = 1e-5;
    const Mat3 d = (exp_so3((t + h) * w) - exp_so3((t - h) * w)) / (2.0 * h);
    // Truncation |w|^3 h^2 / 6 (< 1e-8 here) plus rounding 1e-16 / h.
    CHECK(max_abs(d - exp_so3(t * w) * skew(w)) <= 1e-8);
    CHECK((vee(exp_so3(t * w).transpose() * d) - w).norm() <= 1e-8);
  }
}

TEST_CASE("exp/log round trip: Eigen's angle-axis of exp_so3(phi) gives back phi for |phi| < pi", "[core][so3]") {
  Rng rng(36);
  for (int k = 0; k < 500; ++k) {
    const Vec3 phi = rng.unit() * rng.uniform(1e-6, kPi - 1e-6);
    const Eigen::AngleAxisd log(exp_so3(phi));  // Eigen's log of the matrix (no so3.hpp code)
    // Near th = pi the axis is recovered from R + R^T, whose error grows like eps / (pi - th).
    CHECK((log.angle() * log.axis() - phi).norm() <= 1e-9);
    // The other way: exp of the logarithm of a random rotation is that rotation.
    const Mat3 R = rng.rotation().toRotationMatrix();
    const Eigen::AngleAxisd l(R);
    CHECK(max_abs(exp_so3(l.angle() * l.axis()) - R) <= 1e-13);
  }
}

TEST_CASE("the small-angle branch (|phi| < 1e-9) agrees with Rodrigues and stays in SO(3)", "[core][so3]") {
  Rng rng(37);
  for (int k = 0; k < 200; ++k) {
    const Vec3 n = rng.unit();
    for (double th : {0.0, 1e-15, 1e-12, 0.999e-9, 1.001e-9}) {
      const Mat3 R = exp_so3(th * n);
      // I + K + K^2 / 2 differs from the series in the th^3 / 6 term, far below rounding here.
      CHECK(max_abs(R - angle_axis(th * n)) <= 1e-15);
      CHECK(so3_defect(R) <= 1e-15);
      CHECK((R * Vec3::UnitX() - (Vec3::UnitX() + th * n.cross(Vec3::UnitX()))).norm() <= 1e-15);  // first order
    }
  }
}

TEST_CASE("quaternion <-> matrix: |q| = 1, q v = R v, q = (cos th/2, sin th/2 n)", "[core][so3]") {
  Rng rng(38);
  for (int k = 0; k < 500; ++k) {
    const Vec3 n = rng.unit();
    const double th = rng.uniform(0.0, 2.0 * kPi);
    const Mat3 R = exp_so3(th * n);
    const Quat q(R);
    CHECK(std::abs(q.norm() - 1.0) <= 4e-16 * 4);  // a few ulps of 1
    CHECK(max_abs(q.toRotationMatrix() - R) <= 1e-14);
    const Vec3 v = rng.vec(-1.0, 1.0);
    CHECK((q * v - R * v).norm() <= 1e-14);  // types.hpp: R = q.toRotationMatrix() rotates B -> W
    // Half-angle closed form, up to the sign of q (q and -q are one rotation).
    const Quat expected(std::cos(th / 2), std::sin(th / 2) * n.x(), std::sin(th / 2) * n.y(), std::sin(th / 2) * n.z());
    CHECK(std::min((q.coeffs() - expected.coeffs()).norm(), (q.coeffs() + expected.coeffs()).norm()) <= 1e-13);
    // Composition is multiplication in both representations.
    const Quat p = rng.rotation();
    CHECK(max_abs((p * q).toRotationMatrix() - p.toRotationMatrix() * R) <= 1e-14);
  }
}

TEST_CASE("so3_defect measures the distance from SO(3): 0 for rotations, the formula's value otherwise",
          "[core][so3]") {
  CHECK(so3_defect(Mat3::Identity()) == 0.0);
  // A reflection is orthogonal with det = -1: defect |-1 - 1| = 2.
  CHECK(so3_defect(Vec3(1.0, 1.0, -1.0).asDiagonal()) == Approx(2.0).margin(1e-15));
  // 1.1 I: R^T R - I = 0.21 I, det - 1 = 1.1^3 - 1 = 0.331; the larger wins.
  CHECK(so3_defect(1.1 * Mat3::Identity()) == Approx(0.331).margin(1e-14));
  // A shear of s off the diagonal: R^T R - I has s and s^2 entries, det = 1, so the defect is max(s, s^2).
  Mat3 shear = Mat3::Identity();
  shear(0, 1) = 0.5;
  CHECK(so3_defect(shear) == Approx(0.5).margin(1e-15));
  // A rotation perturbed by e in one entry is about e from SO(3).
  Mat3 R = exp_so3(Vec3(0.3, -0.2, 0.9));
  R(1, 2) += 1e-6;
  CHECK(so3_defect(R) >= 0.5e-6);
  CHECK(so3_defect(R) <= 2.1e-6);
}

TEST_CASE("all_finite is false for NaN and infinity in any component", "[core][so3]") {
  CHECK(all_finite(Vec3(1.0, -2.0, std::numeric_limits<double>::max())));
  for (int i = 0; i < 3; ++i) {
    for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                       -std::numeric_limits<double>::infinity()}) {
      Vec3 a(0.1, 0.2, 0.3);
      a[i] = bad;
      CHECK_FALSE(all_finite(a));
    }
  }
}
