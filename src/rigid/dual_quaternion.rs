//! Unit dual quaternions `q_r + ε q_d`: the real part `q_r` is the
//! rotation's quaternion, the dual part `q_d = ½ t q_r` (Hamilton product,
//! `t` the pure quaternion `(0, t)`), as scipy's `as_dual_quat` and
//! gl-matrix `quat2` (`[qx, qy, qz, qw, dx, dy, dz, dw]` in the order
//! `Xyzw`).

use glam::DQuat;

use crate::error::{finite, Error};
use crate::norm;
use crate::rotation::{canonical, QuaternionOrder};

use super::RigidTransform;

/// The Hamilton product `a b`.
fn product(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    // [w, x, y, z]
    [
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ]
}

impl RigidTransform {
    /// The transform of a dual quaternion given as 8 numbers: the real part
    /// (the rotation) and then the dual part, each in `order` (`Xyzw` is
    /// gl-matrix `quat2` and scipy's default, `Wxyz` scipy's
    /// `scalar_first=True`). Normalised as scipy does: both parts are divided
    /// by the real part's norm, and the dual part's component along the real
    /// part is removed (restoring `q_r · q_d = 0`); the translation is
    /// `2 vec(q_d q̄_r)` (the removed component only changes the scalar part
    /// of `q_d q̄_r`, so it is computed from the vector part directly).
    /// Refused: a non-finite number, and a zero real part (scipy returns the
    /// identity for it), which has no rotation.
    ///
    /// ```
    /// use rotations::{QuaternionOrder, RigidTransform};
    /// // gl-matrix: quat2.fromRotationTranslation(out, [0, 0, 0, 1], [2, 4, 6])
    /// let tf = RigidTransform::from_dual_quaternion(
    ///     [0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 3.0, 0.0],
    ///     QuaternionOrder::Xyzw,
    /// )?;
    /// assert_eq!(tf.translation(), [2.0, 4.0, 6.0]);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_dual_quaternion(
        dq: [f64; 8],
        order: QuaternionOrder,
    ) -> Result<RigidTransform, Error> {
        for (i, value) in dq.iter().enumerate() {
            finite(|| format!("dual quaternion[{i}]"), *value)?;
        }
        let real = order.read([dq[0], dq[1], dq[2], dq[3]]);
        let dual = order.read([dq[4], dq[5], dq[6], dq[7]]);
        let real = [real.w, real.x, real.y, real.z];
        let dual = [dual.w, dual.x, dual.y, dual.z];
        let real_norm = norm::norm(&real);
        let unit = norm::normalize(real).ok_or(Error::ZeroRealPart)?;
        let dual = dual.map(|v| v / real_norm);
        let conjugate = [unit[0], -unit[1], -unit[2], -unit[3]];
        let p = product(dual, conjugate);
        let translation = [2.0 * p[1], 2.0 * p[2], 2.0 * p[3]];
        if !translation.iter().all(|v| v.is_finite()) {
            return Err(Error::Overflow {
                argument: "the translation (2·dual part / real part)",
            });
        }
        let [w, x, y, z] = unit;
        Ok(RigidTransform {
            rotation: canonical(DQuat::from_xyzw(x, y, z, w)),
            translation: translation.map(|v| v + 0.0),
        })
    }

    /// The unit dual quaternion as 8 numbers: the real part (the canonical
    /// quaternion of the rotation, `w ≥ 0` as
    /// [`Rotation::to_quaternion`](crate::Rotation::to_quaternion)), then the
    /// dual part `½ t q_r`, each in `order`. (scipy's `as_dual_quat` gives
    /// either sign.)
    ///
    /// ```
    /// use rotations::{QuaternionOrder, RigidTransform};
    /// let tf = RigidTransform::from_translation([2.0, 4.0, 6.0])?;
    /// assert_eq!(
    ///     tf.to_dual_quaternion(QuaternionOrder::Wxyz),
    ///     [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0]
    /// );
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn to_dual_quaternion(&self, order: QuaternionOrder) -> [f64; 8] {
        let q = self.rotation;
        let real = [q.w, q.x, q.y, q.z];
        let [tx, ty, tz] = self.translation;
        // Halved first (exact, but for subnormals): every component of ½t·q
        // is then at most ½·√3·max|tᵢ|, so none overflows.
        let dual = product([0.0, 0.5 * tx, 0.5 * ty, 0.5 * tz], real).map(|v| v + 0.0);
        let write = |v: [f64; 4]| {
            order.write(crate::Quaternion {
                w: v[0],
                x: v[1],
                y: v[2],
                z: v[3],
            })
        };
        let (r, d) = (write(real), write(dual));
        [r[0], r[1], r[2], r[3], d[0], d[1], d[2], d[3]]
    }
}
