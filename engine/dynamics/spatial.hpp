#pragma once
// 6D spatial algebra (Featherstone, "Rigid Body Dynamics Algorithms", ch. 2)
// with Eigen fixed-size types. Spatial vectors are in Featherstone's order:
//   motion m = [ω; v]  (angular, then linear velocity of the frame origin)
//   force  f = [n; f]  (moment about the frame origin, then force)
// All functions are small inline expressions; nothing allocates.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace terrace::spatial {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;

inline Mat3 skew(const Vec3& v) {
  Mat3 S;
  S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return S;
}

inline Vec6 motion(const Vec3& w, const Vec3& v) {
  Vec6 m;
  m << w, v;
  return m;
}

// Spatial cross products: crm(v) m = v ×  m (motion), crf(v) f = v ×* f (force).
inline Vec6 crossMotion(const Vec6& v, const Vec6& m) {
  const Vec3 w = v.head<3>(), vl = v.tail<3>();
  Vec6 out;
  out.head<3>() = w.cross(m.head<3>());
  out.tail<3>() = w.cross(m.tail<3>()) + vl.cross(m.head<3>());
  return out;
}
inline Vec6 crossForce(const Vec6& v, const Vec6& f) {
  const Vec3 w = v.head<3>(), vl = v.tail<3>();
  Vec6 out;
  out.head<3>() = w.cross(f.head<3>()) + vl.cross(f.tail<3>());
  out.tail<3>() = w.cross(f.tail<3>());
  return out;
}

// Plücker transform ^B X_A from frame A to frame B, stored as (E, r):
// E rotates A coordinates into B coordinates (E = Rᵀ for R the orientation of B
// in A) and r is B's origin in A coordinates.
struct Transform {
  Mat3 E = Mat3::Identity();
  Vec3 r = Vec3::Zero();

  // motion A -> B:  [E ω; E (v − r × ω)]
  Vec6 apply(const Vec6& m) const {
    const Vec3 w = m.head<3>();
    Vec6 out;
    out.head<3>() = E * w;
    out.tail<3>() = E * (m.tail<3>() - r.cross(w));
    return out;
  }
  // motion B -> A (X⁻¹ m)
  Vec6 applyInverse(const Vec6& m) const {
    const Vec3 w = E.transpose() * m.head<3>();
    Vec6 out;
    out.head<3>() = w;
    out.tail<3>() = E.transpose() * m.tail<3>() + r.cross(w);
    return out;
  }
  // force B -> A (Xᵀ f):  [Eᵀ n + r × Eᵀ f; Eᵀ f]
  Vec6 applyTransposeForce(const Vec6& f) const {
    const Vec3 fl = E.transpose() * f.tail<3>();
    Vec6 out;
    out.head<3>() = E.transpose() * f.head<3>() + r.cross(fl);
    out.tail<3>() = fl;
    return out;
  }
};

// Spatial inertia in compact form about a frame origin:
//   I = [Ī, [h]×; [h]×ᵀ, m 1],  h = m c (first moment), Ī = I_c − m [c]×² (rotational inertia about the origin).
struct Inertia {
  double m = 0.0;
  Vec3 h = Vec3::Zero();
  Mat3 I = Mat3::Zero();

  static Inertia fromCom(double mass, const Vec3& com, const Mat3& I_com) {
    Inertia out;
    out.m = mass;
    out.h = mass * com;
    const Mat3 C = skew(com);
    out.I = I_com - mass * C * C;
    return out;
  }
  Vec6 operator*(const Vec6& v) const {
    const Vec3 w = v.head<3>(), vl = v.tail<3>();
    Vec6 out;
    out.head<3>() = I * w + h.cross(vl);
    out.tail<3>() = m * vl - h.cross(w);
    return out;
  }
  Inertia& operator+=(const Inertia& o) {
    m += o.m;
    h += o.h;
    I += o.I;
    return *this;
  }
  // Re-expressed in a parent frame A, this frame having orientation R and
  // origin r in A (i.e. ^B X_Aᵀ I ^B X_A).
  Inertia toParent(const Mat3& R, const Vec3& r) const {
    Inertia out;
    const Vec3 hR = R * h;
    out.m = m;
    out.h = hR + m * r;
    const Mat3 Sr = skew(r), Sh = skew(hR);
    out.I = R * I * R.transpose() - (Sh * Sr + Sr * Sh + m * Sr * Sr);
    return out;
  }
  // Rotational inertia about the centre of mass (zero when massless).
  Mat3 aboutCom() const {
    if (!(m > 0.0)) return Mat3::Zero();
    const Mat3 S = skew(h);
    return I + S * S / m;
  }
};

}  // namespace terrace::spatial
