//! Interpolation between rotations.

use glam::DQuat;

use crate::error::{finite, Error};
use crate::fastmath;
use crate::lanes::{Quat, Real};
use crate::norm;
use crate::rotation::Rotation;

/// Which of the two great-circle arcs between two rotations to follow.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SlerpPath {
    /// The shorter arc (angle ≤ 180°): what "slerp" usually means.
    Shortest,
    /// The longer arc (angle ≥ 180°), the other way round.
    Longest,
}

/// The angle between two unit quaternions on S³, signs as given: in [0, π].
fn arc_angle(a: DQuat, b: DQuat) -> f64 {
    2.0 * fastmath::atan2(
        norm::norm(&(a - b).to_array()),
        norm::norm(&(a + b).to_array()),
    )
}

/// Spherical linear interpolation of two unit quaternions. For the shortest
/// path `b` is negated when `a·b < 0` (at exactly 0, both arcs are equally
/// long and `b` is kept as given); for the longest path it is negated when
/// `a·b ≥ 0`, so at exactly 0 it takes the arc the shortest path does not.
/// `Ω = 2·atan2(|a−b|, |a+b|)`; for t in [0, 1] (and `sin Ω` not small) the
/// weights are `sin((1−t)Ω)/sin Ω`, `sin(tΩ)/sin Ω` (or `1−t`, `t` at
/// `Ω = 0`). Otherwise — extrapolation, or a long path near a full turn —
/// the point is `a cos(tΩ) + u sin(tΩ)`, with `u` the unit direction from `a`
/// towards `b` in their plane, which stays accurate for large |t|.
pub(crate) fn slerp_unit(a: DQuat, b: DQuat, t: f64, path: SlerpPath) -> Result<DQuat, Error> {
    if path == SlerpPath::Shortest && (0.0..=1.0).contains(&t) {
        let lift = |q: DQuat| Quat {
            w: q.w,
            x: q.x,
            y: q.y,
            z: q.z,
        };
        let (q, plain) = shortest_slerp_lanes(lift(a), lift(b), t);
        if plain {
            return Ok(DQuat::from_xyzw(q.x, q.y, q.z, q.w));
        }
    }
    let flip = match path {
        SlerpPath::Shortest => a.dot(b) < 0.0,
        SlerpPath::Longest => a.dot(b) >= 0.0,
    };
    let b = if flip { -b } else { b };
    let omega = arc_angle(a, b);
    let q = if omega == 0.0 {
        a * (1.0 - t) + b * t
    } else if (0.0..=1.0).contains(&t) && omega <= 0.75 * std::f64::consts::PI {
        let s = fastmath::sin(omega);
        a * (fastmath::sin((1.0 - t) * omega) / s) + b * (fastmath::sin(t * omega) / s)
    } else {
        let angle = t * omega;
        if !angle.is_finite() {
            return Err(Error::Overflow {
                argument: "t × the angle between the rotations",
            });
        }
        let towards = b - a * a.dot(b);
        let u = norm::normalize(towards.to_array()).ok_or_else(|| Error::Undefined {
            what: "the long path between two equal rotations has no direction; use slerp for the short one",
        })?;
        let (s, c) = fastmath::sin_cos(angle);
        a * c + DQuat::from_array(u) * s
    };
    let [w, x, y, z] = norm::normalize([q.w, q.x, q.y, q.z]).unwrap_or([a.w, a.x, a.y, a.z]);
    Ok(DQuat::from_xyzw(x, y, z, w))
}

/// The common case of shortest-path slerp per lane, for `t` in [0, 1]: the
/// point `a sin((1−t)Ω)/sin Ω + b sin(tΩ)/sin Ω`, normalised, from weights
/// scaled by about `4 sin Ω` (which the normalisation removes: no division). The
/// mask is false for lanes that need the general code (the quaternions
/// equal or nearly so, where |a − b|² needs rescaling). In four steps,
/// which the batch kernel runs a block of elements apart (the same
/// operations).
#[inline(always)]
pub(crate) fn shortest_slerp_lanes<R: Real>(a: Quat<R>, b: Quat<R>, t: f64) -> (Quat<R>, R::Mask) {
    let (a, b, distances, in_range) = slerp_ends_lanes(a, b);
    let weights = slerp_weights_lanes(slerp_angle_lanes(distances, t));
    slerp_point_lanes(a, b, weights, in_range)
}

/// The first step of [`shortest_slerp_lanes`]: the endpoints (b's sign
/// chosen for the shorter arc), `|a − b|`, `|a + b|` and their squares, and
/// whether the squares are in the plain range.
#[inline(always)]
pub(crate) fn slerp_ends_lanes<R: Real>(
    a: Quat<R>,
    b: Quat<R>,
) -> (Quat<R>, Quat<R>, [R; 4], R::Mask) {
    let dot = a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
    let b = b.scale(R::select(
        dot.lt(R::splat(0.0)),
        R::splat(-1.0),
        R::splat(1.0),
    ));
    let squares = |p: [R; 4]| p[0] * p[0] + p[1] * p[1] + p[2] * p[2] + p[3] * p[3];
    let difference = squares([a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w]);
    let sum = squares([a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w]);
    let in_range = |s: R| s.gt(R::splat(1e-290)) & s.lt(R::splat(1e290));
    (
        a,
        b,
        [difference.sqrt(), sum.sqrt(), difference, sum],
        in_range(difference) & in_range(sum),
    )
}

/// The second step of [`shortest_slerp_lanes`]: `[tΩ, S, C, T]` with
/// `S = 2|a − b||a + b| = T sin Ω` and `C = |a + b|² − |a − b|² = T cos Ω`,
/// `T = |a − b|² + |a + b|²` (4, up to the inputs' last-ulp norms).
#[inline(always)]
pub(crate) fn slerp_angle_lanes<R: Real>([d, e, difference, sum]: [R; 4], t: f64) -> [R; 4] {
    // |a − b| = 2 sin(Ω/2) and |a + b| = 2 cos(Ω/2): sin Ω and cos Ω need
    // no trigonometry.
    let omega = R::splat(2.0) * fastmath::first_quadrant_atan2_lanes(d, e).0;
    [
        R::splat(t) * omega,
        R::splat(2.0) * d * e,
        sum - difference,
        difference + sum,
    ]
}

/// The third step of [`shortest_slerp_lanes`]: the weights of `a` and `b`,
/// `sin((1−t)Ω)/sin Ω = cos tΩ − cos Ω sin tΩ / sin Ω` and `sin tΩ / sin Ω`,
/// times `S` (tΩ is in [0, π/2]: the first quadrant's sin_cos).
#[inline(always)]
pub(crate) fn slerp_weights_lanes<R: Real>([angle, s, c, total]: [R; 4]) -> [R; 2] {
    let (sin_t, cos_t) = fastmath::sin_cos_first_quadrant_lanes(angle);
    [s * cos_t - c * sin_t, total * sin_t]
}

/// The last step of [`shortest_slerp_lanes`]: the point, normalised, and
/// the mask (`in_range` and a plain norm: the weights' scale `S` ≈ 4 sin Ω
/// is at least about 4|a − b|, so a plain |a − b|² gives a plain norm).
#[inline(always)]
pub(crate) fn slerp_point_lanes<R: Real>(
    a: Quat<R>,
    b: Quat<R>,
    [wa, wb]: [R; 2],
    in_range: R::Mask,
) -> (Quat<R>, R::Mask) {
    let q = Quat {
        w: a.w * wa + b.w * wb,
        x: a.x * wa + b.x * wb,
        y: a.y * wa + b.y * wb,
        z: a.z * wa + b.z * wb,
    };
    let (q, plain) = crate::rotation::normalize_lanes(q);
    (q, in_range & plain)
}

impl Rotation {
    /// Spherical linear interpolation: constant angular speed along the
    /// shortest path from `self` (t = 0) to `other` (t = 1). `t` must be
    /// finite; outside [0, 1] it extrapolates along the same great circle.
    /// When the two are exactly 180° apart the path is the one through the
    /// quaternions as stored.
    ///
    /// ```
    /// use rotations::Rotation;
    /// let a = Rotation::identity();
    /// let b = Rotation::from_rotation_vector([0.0, 0.0, 1.0])?;
    /// let half = a.slerp(&b, 0.5)?;
    /// assert!((half.angle_to(&a) - 0.5).abs() < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn slerp(&self, other: &Rotation, t: f64) -> Result<Rotation, Error> {
        self.slerp_along(other, t, SlerpPath::Shortest)
    }

    /// Slerp along the longer arc (the other way round, angle ≥ 180°). For
    /// rotations exactly 180° apart it takes the arc [`slerp`](Self::slerp)
    /// does not; between two equal rotations it is an error (no direction).
    ///
    /// ```
    /// use rotations::Rotation;
    /// let a = Rotation::identity();
    /// let b = Rotation::from_rotation_vector([0.0, 0.0, 0.5])?;
    /// let half = a.slerp_long(&b, 0.5)?; // halfway the long way: 180° − 0.25 rad the other side
    /// assert!((half.angle_to(&a) - (std::f64::consts::PI - 0.25)).abs() < 1e-14);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn slerp_long(&self, other: &Rotation, t: f64) -> Result<Rotation, Error> {
        self.slerp_along(other, t, SlerpPath::Longest)
    }

    /// Slerp along the chosen arc.
    pub fn slerp_along(
        &self,
        other: &Rotation,
        t: f64,
        path: SlerpPath,
    ) -> Result<Rotation, Error> {
        finite(|| "t".to_owned(), t)?;
        Ok(Rotation::from_unit(slerp_unit(
            self.unit(),
            other.unit(),
            t,
            path,
        )?))
    }

    /// Normalised linear interpolation of the quaternions (shortest path):
    /// cheaper than slerp and on the same arc, but **not constant-speed**
    /// (it moves faster in the middle); exact at t = 0 and 1.
    ///
    /// ```
    /// use rotations::Rotation;
    /// let a = Rotation::identity();
    /// let b = Rotation::from_rotation_vector([0.0, 0.0, 1.0])?;
    /// assert!((a.nlerp(&b, 0.5)?.angle_to(&a) - 0.5).abs() < 1e-15); // the midpoint agrees
    /// assert!((a.nlerp(&b, 0.25)?.angle_to(&a) - 0.25).abs() > 1e-4); // elsewhere it does not
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn nlerp(&self, other: &Rotation, t: f64) -> Result<Rotation, Error> {
        finite(|| "t".to_owned(), t)?;
        let (a, b) = (self.unit(), other.unit());
        let b = if a.dot(b) < 0.0 { -b } else { b };
        let q = a * (1.0 - t) + b * t;
        if !q.is_finite() {
            return Err(Error::Overflow {
                argument: "t × the quaternions (t is too large for nlerp)",
            });
        }
        let [w, x, y, z] = norm::normalize([q.w, q.x, q.y, q.z]).ok_or_else(|| Error::Undefined {
            what: "nlerp passes through the zero quaternion at this t; use slerp to extrapolate this far",
        })?;
        Ok(Rotation::from_unit(DQuat::from_xyzw(x, y, z, w)))
    }

    /// The fractional power `Rᵗ = exp(t·log R)`: the same axis, `t` times the
    /// angle (the angle of `R` taken in [0, π]). `pow(0.5)` is the halfway
    /// rotation from the identity, `pow(-1)` the inverse.
    ///
    /// ```
    /// use rotations::Rotation;
    /// let r = Rotation::from_rotation_vector([0.0, 0.6, 0.0])?;
    /// assert!((r.pow(0.5)?.to_rotation_vector()[1] - 0.3).abs() < 1e-16);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn pow(&self, exponent: f64) -> Result<Rotation, Error> {
        finite(|| "exponent".to_owned(), exponent)?;
        let a = self.to_axis_angle();
        let angle = exponent * a.angle;
        if !angle.is_finite() {
            return Err(Error::Overflow {
                argument: "exponent × angle",
            });
        }
        if a.angle == 0.0 {
            return Ok(Rotation::IDENTITY);
        }
        Rotation::from_axis_angle(a.axis, angle)
    }
}

/// Piecewise slerp through keyframes at strictly increasing times, like
/// scipy's `Slerp`. Between two keys it is [`Rotation::slerp`]; a time
/// outside the keys is an error (scipy raises too).
///
/// ```
/// use rotations::{KeyframeSlerp, Rotation};
/// let keys = vec![Rotation::identity(), Rotation::from_rotation_vector([0.0, 0.0, 1.0])?];
/// let slerp = KeyframeSlerp::new(vec![0.0, 2.0], keys)?;
/// assert!((slerp.at(1.0)?.to_rotation_vector()[2] - 0.5).abs() < 1e-15);
/// assert!(slerp.at(3.0).is_err());
/// # Ok::<(), rotations::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct KeyframeSlerp {
    times: Vec<f64>,
    rotations: Vec<Rotation>,
}

impl KeyframeSlerp {
    /// Keyframes: one rotation per time. Needs at least two keys, finite and
    /// strictly increasing times, and as many rotations as times.
    pub fn new(times: Vec<f64>, rotations: Vec<Rotation>) -> Result<KeyframeSlerp, Error> {
        check_keys(&times, &rotations)?;
        Ok(KeyframeSlerp { times, rotations })
    }

    /// The key times.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// The key rotations.
    pub fn rotations(&self) -> &[Rotation] {
        &self.rotations
    }

    /// The rotation at time `t`, which must lie within the key times.
    pub fn at(&self, t: f64) -> Result<Rotation, Error> {
        let i = segment(&self.times, t)?;
        let (t0, t1) = (self.times[i], self.times[i + 1]);
        let mut u = (t - t0) / (t1 - t0);
        if !u.is_finite() {
            // The span overflowed (times near ±f64::MAX): halve everything.
            u = (0.5 * t - 0.5 * t0) / (0.5 * t1 - 0.5 * t0);
        }
        let u = u.clamp(0.0, 1.0);
        self.rotations[i].slerp(&self.rotations[i + 1], u)
    }

    /// The rotations at many times, each within the key times; an error names
    /// the index of the first time that fails.
    ///
    /// ```
    /// use rotations::{KeyframeSlerp, Rotation};
    /// let keys = vec![Rotation::identity(), Rotation::from_rotation_vector([0.0, 0.0, 1.0])?];
    /// let slerp = KeyframeSlerp::new(vec![0.0, 1.0], keys)?;
    /// let frames = slerp.sample(&[0.0, 0.5, 1.0])?;
    /// assert!((frames[1].to_rotation_vector()[2] - 0.5).abs() < 1e-15);
    /// assert!(slerp.sample(&[0.5, 2.0]).is_err()); // times[1] is outside the keys
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn sample(&self, times: &[f64]) -> Result<Vec<Rotation>, Error> {
        at_each(times, |t| self.at(t))
    }
}

/// `f` at every time, in order; the first error is tagged with the index of
/// its time. The result is allocated once, and running out of memory is an error.
pub(crate) fn at_each<T>(
    times: &[f64],
    f: impl Fn(f64) -> Result<T, Error>,
) -> Result<Vec<T>, Error> {
    let mut out = crate::allocation::reserved(times.len())?;
    for (i, &t) in times.iter().enumerate() {
        out.push(f(t).map_err(|e| e.at_index(i))?);
    }
    Ok(out)
}

/// Checks keyframes: as many rotations as times, at least two, times finite
/// and strictly increasing.
pub(crate) fn check_keys(times: &[f64], rotations: &[Rotation]) -> Result<(), Error> {
    if times.len() != rotations.len() {
        return Err(Error::UnequalCounts {
            first: "times",
            first_count: times.len(),
            second: "rotations",
            second_count: rotations.len(),
        });
    }
    if times.len() < 2 {
        return Err(Error::TooFewKeys { count: times.len() });
    }
    for (i, t) in times.iter().enumerate() {
        finite(|| format!("times[{i}]"), *t)?;
        if i > 0 && *t <= times[i - 1] {
            return Err(Error::NotIncreasing {
                argument: "times",
                index: i,
                value: *t,
                previous: times[i - 1],
            });
        }
    }
    Ok(())
}

/// The index `i` of the key segment `[times[i], times[i + 1]]` holding `t`,
/// which must be finite and within the key times.
pub(crate) fn segment(times: &[f64], t: f64) -> Result<usize, Error> {
    finite(|| "t".to_owned(), t)?;
    let (first, last) = (times[0], times[times.len() - 1]);
    if !(first..=last).contains(&t) {
        return Err(Error::OutOfRange {
            argument: "t".to_owned(),
            value: t,
            min: first,
            max: last,
        });
    }
    Ok(times
        .partition_point(|&key| key <= t)
        .clamp(1, times.len() - 1)
        - 1)
}
