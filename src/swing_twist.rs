//! Swing-twist decomposition: a rotation split into a twist about a given
//! axis and a swing about an axis perpendicular to it, `r = swing · twist`.

use glam::DQuat;

use crate::align::{cross, power_of_two_scale};
use crate::angle::positive_zero;
use crate::error::{finite, Error};
use crate::norm;
use crate::rotation::{canonical, Rotation};

/// The result of [`Rotation::swing_twist`]: `r = swing · twist`.
#[derive(Clone, Copy, Debug)]
pub struct SwingTwist {
    /// The rotation about an axis perpendicular to the given axis (acts second).
    pub swing: Rotation,
    /// The rotation about the given axis (acts first).
    pub twist: Rotation,
    /// The angle of `twist` about the given axis (normalised), in (−π, π],
    /// its sign by the right-hand rule about the axis as given.
    pub twist_angle: f64,
}

/// `axis` checked (finite, non-zero) and normalised.
pub(crate) fn unit_axis(argument: &'static str, axis: [f64; 3]) -> Result<[f64; 3], Error> {
    for (i, x) in axis.iter().enumerate() {
        finite(|| format!("{argument}[{i}]"), *x)?;
    }
    norm::normalize(axis).ok_or(Error::ZeroLength { argument })
}

/// `a·b` as if computed in twice the precision, then rounded (Ogita, Rump and
/// Oishi's Dot2, with fused multiply-adds): correct to about an ulp of the
/// result even when the terms cancel, so its sign is right whenever the exact
/// dot product is not below the underflow range.
fn accurate_dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    let two_product = |x: f64, y: f64| {
        let p = x * y;
        (p, x.mul_add(y, -p))
    };
    let (mut sum, mut error) = two_product(a[0], b[0]);
    for i in 1..3 {
        let (p, e) = two_product(a[i], b[i]);
        let s = sum + p;
        let z = s - sum;
        error += ((sum - (s - z)) + (p - z)) + e;
        sum = s;
    }
    sum + error
}

impl Rotation {
    /// Splits the rotation into `swing · twist`: `twist` turns about `axis`
    /// (any non-zero length; normalised) and acts first, `swing` turns about
    /// an axis perpendicular to `axis`. This is the twist that leaves the
    /// least swing: with `q = (w, v)` canonical (`w ≥ 0`) and `n` the unit
    /// axis, `t = v·n` (computed as if in twice the precision, so that its
    /// sign and relative accuracy survive cancellation), the twist is
    /// `(w, t n)` normalised and its angle `2·atan2(t, w)`, in (−π, π] (a
    /// half twist, `w = 0`, is +π), signed by the
    /// right-hand rule about `axis` as given. The swing is written in closed
    /// form, `(m, (w v⊥ − t v×n)/m)` with `m = √(w² + t²)`, `v⊥ = v − t n`,
    /// which needs no division of small numbers.
    ///
    /// Exact cases: when `t` is exactly 0 (the rotation's axis perpendicular
    /// to `axis`, or the identity) the twist is exactly the identity and the
    /// swing is the rotation itself; that includes the degenerate case `t = 0`
    /// and `w = 0` (a half turn about a perpendicular axis), where no twist
    /// direction is defined. At a half turn about `axis` the swing is the
    /// identity and the twist angle is π.
    ///
    /// ```
    /// use rotations::Rotation;
    /// let r = Rotation::from_euler(rotations::EulerSequence::parse("ZYX")?, [0.7, 0.3, 0.0])?;
    /// let st = r.swing_twist([0.0, 0.0, 1.0])?;
    /// assert!(st.swing.compose(&st.twist).angle_to(&r) < 1e-15);
    /// let perpendicular = Rotation::from_axis_angle([1.0, 0.0, 0.0], 1.0)?;
    /// let st = perpendicular.swing_twist([0.0, 0.0, 5.0])?;
    /// assert_eq!(st.twist_angle, 0.0);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn swing_twist(&self, axis: [f64; 3]) -> Result<SwingTwist, Error> {
        let n = unit_axis("axis", axis)?;
        let q = canonical(self.unit());
        let (w, v) = (q.w, [q.x, q.y, q.z]);
        // t = v·n = (v·a)/|a| for the axis a scaled by powers of two (exact) to a
        // largest component in [1, 2); twice, as one scale stops at 2¹⁰⁰⁰ (an axis
        // of 1e-314 would stay near 1e-13 and v·a underflow).
        let once = axis.map(|x| x * power_of_two_scale(axis));
        let scaled = once.map(|x| x * power_of_two_scale(once));
        let t = accurate_dot(v, scaled) / norm::norm(&scaled);
        if t == 0.0 {
            return Ok(SwingTwist {
                swing: Rotation::from_unit(q),
                twist: Rotation::IDENTITY,
                twist_angle: 0.0,
            });
        }
        // c, s: the twist's cos and sin of half the angle, from (w, t) scaled by a
        // power of two (exact) so that neither is subnormal: c² + s² = 1 to an ulp
        // however small w and t are. m = |(w, t)|, the swing's w before normalising.
        let k = power_of_two_scale([w, t, 0.0]);
        let (wk, tk) = (w * k, t * k);
        let mk = norm::norm(&[wk, tk]);
        let (c, s) = (wk / mk, tk / mk);
        let m = mk / k;
        let mut twist_angle = 2.0 * s.atan2(c);
        if c == 0.0 {
            twist_angle = std::f64::consts::PI;
        }
        let twist = DQuat::from_xyzw(s * n[0], s * n[1], s * n[2], c);
        // swing = q · twist⁻¹ = (m, c v⊥ − s (v × n)).
        let vxn = cross(v, n);
        let perpendicular = [0, 1, 2].map(|i| v[i] - t * n[i]);
        let sv = [0, 1, 2].map(|i| c * perpendicular[i] - s * vxn[i]);
        let [sw, sx, sy, sz] =
            norm::normalize([m, sv[0], sv[1], sv[2]]).unwrap_or([1.0, 0.0, 0.0, 0.0]);
        Ok(SwingTwist {
            swing: Rotation::from_unit(DQuat::from_xyzw(sx, sy, sz, sw)),
            twist: Rotation::from_unit(twist),
            twist_angle: positive_zero(twist_angle),
        })
    }
}
