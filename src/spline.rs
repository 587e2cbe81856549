//! A C² rotation spline through keyframes, like scipy's `RotationSpline`.
//!
//! # The construction
//!
//! Keys `R_0 … R_n` at strictly increasing times `t_0 … t_n`. On segment
//! `i` (length `Δ_i`) the rotation is `R(t) = R_i · exp(θ_i(τ))`,
//! `τ = t − t_i`, where `θ_i` is a cubic rotation vector with `θ_i(0) = 0` and
//! `θ_i(Δ_i) = ρ_i = log(R_i⁻¹ R_{i+1})` (the shortest way; `|ρ_i| ≤ π`, and
//! for keys exactly 180° apart the axis is the canonical one of
//! [`Rotation::to_rotation_vector`]).
//!
//! With `J(θ)` the right Jacobian of SO(3), the body angular velocity is
//! `ω = J(θ) θ̇` and the body angular acceleration is
//! `α = J(θ) θ̈ + N(θ, θ̇)` where `N(θ, v) = (dJ/dε)(θ + ε v)·v`. The
//! unknowns are the body angular velocities `ω_k` at the keys; each cubic is
//! the Hermite cubic with `θ̇_i(0) = ω_i` and `θ̇_i(Δ_i) = J(ρ_i)⁻¹ ω_{i+1}`,
//! so the angular velocity is continuous. Requiring the angular acceleration
//! to be continuous at the inner keys, and zero at both ends (a natural
//! spline), gives for each key `k` (with `J_i = J(ρ_i)`, `N_i` the end-of-
//! segment nonlinear term):
//!
//! ```text
//! k = 0:      (4/Δ₀) ω₀ + (2/Δ₀) J₀⁻¹ ω₁                                  = 6 ρ₀/Δ₀²
//! 0 < k < n:  (2/Δ_{k−1}) J_{k−1} ω_{k−1} + (4/Δ_{k−1} + 4/Δ_k) ω_k
//!                                         + (2/Δ_k) J_k⁻¹ ω_{k+1}       = 6 ρ_{k−1}/Δ_{k−1}² + 6 ρ_k/Δ_k² − N_{k−1}
//! k = n:      (2/Δ_{n−1}) J_{n−1} ω_{n−1} + (4/Δ_{n−1}) ω_n               = 6 ρ_{n−1}/Δ_{n−1}² − N_{n−1}
//! ```
//!
//! a block-tridiagonal system, solved by block elimination; the nonlinear
//! terms are iterated to a fixed point (to rounding, at most 100 rounds).
//! Times are scaled internally by a power of two, so any time unit works.

use glam::{DMat3, DVec3};

use crate::error::Error;
use crate::interpolate::{at_each, check_keys, segment};
use crate::rotation::Rotation;

/// The coefficients of a function of θ = |θ| with a removable singularity at
/// 0: its Taylor series below 0.25, its closed form above.
fn series_or(theta: f64, series: impl Fn(f64) -> f64, closed: impl Fn(f64) -> f64) -> f64 {
    if theta < 0.25 {
        series(theta * theta)
    } else {
        closed(theta)
    }
}

/// `Σ_k coefficients[k] · x^k` for `x = θ²`, terms to k = 10.
fn power_series(x: f64, coefficients: &[f64; TERMS]) -> f64 {
    let mut sum = 0.0;
    let mut power = 1.0;
    for c in coefficients {
        sum += c * power;
        power *= x;
    }
    sum
}

const TERMS: usize = 11;

/// `n!` as the product `1 · 2 · … · n` rounded step by step.
const fn factorial(n: u32) -> f64 {
    let mut product = 1.0;
    let mut i = 1;
    while i <= n {
        product *= i as f64;
        i += 1;
    }
    product
}

/// `(−1)^k`.
const fn sign(k: u32) -> f64 {
    if k % 2 == 0 {
        1.0
    } else {
        -1.0
    }
}

/// The series coefficients, k = 0 … 10, evaluated at compile time (the
/// same IEEE operations as at run time, so the same bits): `(−1)^j · j' /
/// (2j + offset)!` with `j = k + shift` and `j' = 2j` when `shift` is 1
/// (the derivatives' series), else 1.
const fn series(shift: u32, offset: u32) -> [f64; TERMS] {
    let mut c = [0.0; TERMS];
    let mut k = 0;
    while k < TERMS {
        let j = k as u32 + shift;
        c[k] = if shift == 0 {
            sign(j) / factorial(2 * j + offset)
        } else {
            sign(j) * (2 * j) as f64 / factorial(2 * j + offset)
        };
        k += 1;
    }
    c
}

/// Of [`a`]: `(−1)^k / (2k+2)!`.
const A_SERIES: [f64; TERMS] = series(0, 2);
/// Of [`b`]: `(−1)^k / (2k+3)!`.
const B_SERIES: [f64; TERMS] = series(0, 3);
/// Of [`a_prime_over_theta`]: `(−1)^j 2j / (2j+2)!`, j = k + 1.
const A_PRIME_SERIES: [f64; TERMS] = series(1, 2);
/// Of [`b_prime_over_theta`]: `(−1)^j 2j / (2j+3)!`, j = k + 1.
const B_PRIME_SERIES: [f64; TERMS] = series(1, 3);

fn one_minus_cos(theta: f64) -> f64 {
    let s = (0.5 * theta).sin();
    2.0 * s * s
}

/// `(1 − cos θ)/θ²`.
fn a(theta: f64) -> f64 {
    series_or(
        theta,
        |x| power_series(x, &A_SERIES),
        |t| one_minus_cos(t) / (t * t),
    )
}

/// `(θ − sin θ)/θ³`.
fn b(theta: f64) -> f64 {
    series_or(
        theta,
        |x| power_series(x, &B_SERIES),
        |t| (t - t.sin()) / (t * t * t),
    )
}

/// `(1 − (θ/2)·cot(θ/2))/θ²`.
fn c(theta: f64) -> f64 {
    series_or(
        theta,
        |x| {
            1.0 / 12.0
                + x * (1.0 / 720.0
                    + x * (1.0 / 30240.0
                        + x * (1.0 / 1209600.0
                            + x * (1.0 / 47900160.0 + x * 691.0 / 1307674368000.0))))
        },
        |t| (1.0 - 0.5 * t / (0.5 * t).tan()) / (t * t),
    )
}

/// `a'(θ)/θ`.
fn a_prime_over_theta(theta: f64) -> f64 {
    series_or(
        theta,
        |x| power_series(x, &A_PRIME_SERIES),
        |t| t.sin() / (t * t * t) - 2.0 * one_minus_cos(t) / (t * t * t * t),
    )
}

/// `b'(θ)/θ`.
fn b_prime_over_theta(theta: f64) -> f64 {
    series_or(
        theta,
        |x| power_series(x, &B_PRIME_SERIES),
        |t| one_minus_cos(t) / (t * t * t * t) - 3.0 * (t - t.sin()) / (t * t * t * t * t),
    )
}

/// `J(θ) v`: the right Jacobian of SO(3) applied to `v`.
#[inline(never)]
fn jacobian(theta: DVec3, v: DVec3) -> DVec3 {
    let n = theta.length();
    let tv = theta.cross(v);
    v - tv * a(n) + theta.cross(tv) * b(n)
}

/// `J(θ)⁻¹ v`.
#[inline(never)]
fn jacobian_inverse(theta: DVec3, v: DVec3) -> DVec3 {
    let n = theta.length();
    let tv = theta.cross(v);
    v + tv * 0.5 + theta.cross(tv) * c(n)
}

/// `(d/dε) J(θ + ε v) · v`, the part of the angular acceleration that is
/// quadratic in the rate.
#[inline(never)]
fn jacobian_rate_term(theta: DVec3, v: DVec3) -> DVec3 {
    let n = theta.length();
    let tv = theta.cross(v);
    (tv * -a_prime_over_theta(n) + theta.cross(tv) * b_prime_over_theta(n)) * theta.dot(v)
        + v.cross(tv) * b(n)
}

/// `m⁻¹` (out of line: the spline is built once, and each inlined copy of
/// glam's inverse is about 300 bytes of wasm).
#[inline(never)]
fn inverse(m: DMat3) -> DMat3 {
    m.inverse()
}

/// `a b`, out of line.
#[inline(never)]
fn product(a: DMat3, b: DMat3) -> DMat3 {
    a * b
}

/// `m v`, out of line.
#[inline(never)]
fn apply(m: DMat3, v: DVec3) -> DVec3 {
    m * v
}

/// A linear map given by how it acts on vectors, as a matrix.
fn matrix_of(map: impl Fn(DVec3) -> DVec3) -> DMat3 {
    DMat3::from_cols(map(DVec3::X), map(DVec3::Y), map(DVec3::Z))
}

/// The cubic from 0 (tangent `start`) to `rho` (tangent `end`) at `s` in [0, 1],
/// tangents per unit of `s`: `h10 start + h01 rho + h11 end`.
fn hermite(start: DVec3, rho: DVec3, end: DVec3, s: f64) -> DVec3 {
    let r = 1.0 - s;
    start * (s * r * r) + rho * (s * s * (3.0 - 2.0 * s)) + end * (s * s * (s - 1.0))
}

/// d/ds of [`hermite`].
fn hermite_rate(start: DVec3, rho: DVec3, end: DVec3, s: f64) -> DVec3 {
    start * ((1.0 - s) * (1.0 - 3.0 * s))
        + rho * (6.0 * s * (1.0 - s))
        + end * (s * (3.0 * s - 2.0))
}

/// d²/ds² of [`hermite`].
fn hermite_acceleration(start: DVec3, rho: DVec3, end: DVec3, s: f64) -> DVec3 {
    start * (6.0 * s - 4.0) + rho * (6.0 - 12.0 * s) + end * (6.0 * s - 2.0)
}

/// `(later − earlier) / scale` without overflow for times near ±f64::MAX
/// (`scale` is a power of two, so the division is exact).
fn scaled_difference(later: f64, earlier: f64, scale: f64) -> f64 {
    let d = later - earlier;
    if d.is_finite() {
        d / scale
    } else {
        (later * 0.5 - earlier * 0.5) / (scale * 0.5)
    }
}

/// Newton iterations at most (it converges quadratically; a few are typical).
const MAX_NEWTON_STEPS: usize = 60;

/// A C² rotation spline through keyframes: continuous angular velocity and
/// acceleration, zero angular acceleration at both ends (natural). See the
/// [module documentation](self) for the construction.
///
/// ```
/// use rotations::{Rotation, RotationSpline};
/// let keys = vec![
///     Rotation::identity(),
///     Rotation::from_rotation_vector([0.0, 0.0, 1.0])?,
///     Rotation::from_rotation_vector([0.5, 0.0, 1.0])?,
/// ];
/// let spline = RotationSpline::new(vec![0.0, 1.0, 3.0], keys.clone())?;
/// assert!(spline.at(1.0)?.angle_to(&keys[1]) < 1e-15);
/// let w = spline.angular_velocity(0.5)?; // rad per time unit, world frame
/// assert!(w[2] > 0.5);
/// # Ok::<(), rotations::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct RotationSpline {
    times: Vec<f64>,
    rotations: Vec<Rotation>,
    /// Times are divided by this power of two inside.
    scale: f64,
    /// Per segment, the Hermite form of θ: `[Δ·ω_i, ρ_i, Δ·θ̇(Δ)]` and Δ
    /// (scaled time), evaluated in the Hermite basis, which keeps full
    /// accuracy where power-basis coefficients would cancel.
    segments: Vec<([DVec3; 3], f64)>,
}

impl RotationSpline {
    /// Builds the spline. Needs at least two keys, finite strictly
    /// increasing times and one rotation per time.
    pub fn new(times: Vec<f64>, rotations: Vec<Rotation>) -> Result<RotationSpline, Error> {
        check_keys(&times, &rotations)?;
        let n = times.len() - 1;
        let span = (times[n] * 0.5 - times[0] * 0.5) * 2.0;
        let scale = if span.is_finite() && span > 0.0 {
            2f64.powi(span.log2().round() as i32)
        } else {
            2f64.powi(1023)
        };
        let dt: Vec<f64> = (0..n)
            .map(|i| scaled_difference(times[i + 1], times[i], scale))
            .collect();
        if dt.iter().any(|d| !(d.is_finite() && *d > 0.0)) {
            return Err(Error::Overflow {
                argument: "key time difference",
            });
        }
        let rho: Vec<DVec3> = (0..n)
            .map(|i| {
                DVec3::from_array(
                    rotations[i]
                        .difference(&rotations[i + 1])
                        .to_rotation_vector(),
                )
            })
            .collect();
        let jac: Vec<DMat3> = rho.iter().map(|r| matrix_of(|v| jacobian(*r, v))).collect();
        let jac_inv: Vec<DMat3> = rho
            .iter()
            .map(|r| matrix_of(|v| jacobian_inverse(*r, v)))
            .collect();

        let equations = RateEquations {
            dt: &dt,
            rho: &rho,
            jac: &jac,
            jac_inv: &jac_inv,
        };
        let omega = equations.solve()?;
        let segments: Vec<([DVec3; 3], f64)> = (0..n)
            .map(|i| {
                (
                    [omega[i] * dt[i], rho[i], jac_inv[i] * omega[i + 1] * dt[i]],
                    dt[i],
                )
            })
            .collect();
        if segments
            .iter()
            .any(|(h, _)| h.iter().any(|c| !c.is_finite()))
        {
            return Err(Error::Overflow {
                argument: "spline rates (key times too close together)",
            });
        }
        Ok(RotationSpline {
            times,
            rotations,
            scale,
            segments,
        })
    }

    /// The key times.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// Segment, θ, θ̇ and θ̈ (per scaled time) at time `t`.
    fn local(&self, t: f64) -> Result<(usize, DVec3, DVec3, DVec3), Error> {
        let i = segment(&self.times, t)?;
        let ([start, rho, end], d) = self.segments[i];
        let s = (scaled_difference(t, self.times[i], self.scale) / d).clamp(0.0, 1.0);
        Ok((
            i,
            hermite(start, rho, end, s),
            hermite_rate(start, rho, end, s) / d,
            hermite_acceleration(start, rho, end, s) / (d * d),
        ))
    }

    fn rotation_at(&self, i: usize, theta: DVec3) -> Result<Rotation, Error> {
        Ok(self.rotations[i].compose(&Rotation::from_rotation_vector(theta.to_array())?))
    }

    /// The rotation at time `t` (within the key times; outside is an error).
    pub fn at(&self, t: f64) -> Result<Rotation, Error> {
        let (i, theta, _, _) = self.local(t)?;
        self.rotation_at(i, theta)
    }

    /// The rotations at many times, each within the key times; an error names
    /// the index of the first time that fails.
    ///
    /// ```
    /// use rotations::{Rotation, RotationSpline};
    /// let keys = vec![Rotation::identity(), Rotation::from_rotation_vector([0.0, 0.0, 1.0])?];
    /// let spline = RotationSpline::new(vec![0.0, 1.0], keys)?;
    /// assert_eq!(spline.sample(&[0.0, 0.25, 1.0])?.len(), 3);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn sample(&self, times: &[f64]) -> Result<Vec<Rotation>, Error> {
        at_each(times, |t| self.at(t))
    }

    /// The angular velocity at time `t` in the world frame (`Ṙ Rᵀ = [ω]×`),
    /// in radians per unit of time.
    pub fn angular_velocity(&self, t: f64) -> Result<[f64; 3], Error> {
        let (i, theta, rate, _) = self.local(t)?;
        let body = jacobian(theta, rate) / self.scale;
        self.rotation_at(i, theta)?.apply(body.to_array())
    }

    /// The angular velocities at many times (world frame, radians per unit of
    /// time); an error names the index of the first time that fails.
    ///
    /// ```
    /// use rotations::{Rotation, RotationSpline};
    /// let keys = vec![Rotation::identity(), Rotation::from_rotation_vector([0.0, 0.0, 1.0])?];
    /// let spline = RotationSpline::new(vec![0.0, 2.0], keys)?;
    /// let w = spline.angular_velocities(&[0.5, 1.5])?;
    /// assert!((w[0][2] - 0.5).abs() < 1e-12); // two keys: constant 0.5 rad per time unit
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn angular_velocities(&self, times: &[f64]) -> Result<Vec<[f64; 3]>, Error> {
        at_each(times, |t| self.angular_velocity(t))
    }

    /// The angular acceleration at time `t` in the world frame, in radians per
    /// unit of time squared.
    pub fn angular_acceleration(&self, t: f64) -> Result<[f64; 3], Error> {
        let (i, theta, rate, acceleration) = self.local(t)?;
        let body = (jacobian(theta, acceleration) + jacobian_rate_term(theta, rate))
            / (self.scale * self.scale);
        self.rotation_at(i, theta)?.apply(body.to_array())
    }
}

/// The equations for the body angular velocities at the keys (module
/// documentation): block-tridiagonal in the rates, plus the nonlinear term
/// `N_{k−1}(ω_k)`, which is quadratic in `ω_k`.
struct RateEquations<'a> {
    dt: &'a [f64],
    rho: &'a [DVec3],
    jac: &'a [DMat3],
    jac_inv: &'a [DMat3],
}

impl RateEquations<'_> {
    fn segments(&self) -> usize {
        self.dt.len()
    }

    fn lower(&self, k: usize) -> DMat3 {
        self.jac[k - 1] * (2.0 / self.dt[k - 1])
    }

    fn upper(&self, k: usize) -> DMat3 {
        self.jac_inv[k] * (2.0 / self.dt[k])
    }

    fn diagonal(&self, k: usize) -> f64 {
        let left = if k > 0 { 4.0 / self.dt[k - 1] } else { 0.0 };
        let right = if k < self.segments() {
            4.0 / self.dt[k]
        } else {
            0.0
        };
        left + right
    }

    fn rhs(&self, k: usize) -> DVec3 {
        let mut r = DVec3::ZERO;
        if k > 0 {
            r += self.rho[k - 1] * (6.0 / (self.dt[k - 1] * self.dt[k - 1]));
        }
        if k < self.segments() {
            r += self.rho[k] * (6.0 / (self.dt[k] * self.dt[k]));
        }
        r
    }

    /// `N_{k−1}(ω_k)`, the end-of-segment nonlinear term of segment k − 1.
    fn nonlinear(&self, k: usize, omega: DVec3) -> DVec3 {
        jacobian_rate_term(self.rho[k - 1], self.jac_inv[k - 1] * omega)
    }

    /// `F(ω)`: zero at the solution.
    fn residual(&self, omega: &[DVec3]) -> Vec<DVec3> {
        let n = self.segments();
        (0..=n)
            .map(|k| {
                let mut f = omega[k] * self.diagonal(k) - self.rhs(k);
                if k > 0 {
                    f += self.lower(k) * omega[k - 1] + self.nonlinear(k, omega[k]);
                }
                if k < n {
                    f += self.upper(k) * omega[k + 1];
                }
                f
            })
            .collect()
    }

    /// The Newton step `δ` with `F'(ω) δ = −F`, by block elimination (the
    /// diagonal blocks dominate, so no pivoting is needed). The derivative of
    /// the quadratic term is exact: `f(v + u) − f(v) − f(u)` for quadratic `f`.
    #[inline(never)]
    fn newton_step(&self, omega: &[DVec3], residual: &[DVec3]) -> Vec<DVec3> {
        let n = self.segments();
        let diagonal_block = |k: usize| {
            let mut d = DMat3::IDENTITY * self.diagonal(k);
            if k > 0 {
                let (rho, jac_inv) = (self.rho[k - 1], self.jac_inv[k - 1]);
                let v = jac_inv * omega[k];
                let f = |x: DVec3| jacobian_rate_term(rho, x);
                d += matrix_of(|e| {
                    let u = jac_inv * e;
                    f(v + u) - f(v) - f(u)
                });
            }
            d
        };
        let mut d = Vec::with_capacity(n + 1);
        let mut r = Vec::with_capacity(n + 1);
        d.push(diagonal_block(0));
        r.push(-residual[0]);
        for k in 1..=n {
            let m = product(self.lower(k), inverse(d[k - 1]));
            d.push(diagonal_block(k) - product(m, self.upper(k - 1)));
            r.push(-residual[k] - apply(m, r[k - 1]));
        }
        let mut step = vec![DVec3::ZERO; n + 1];
        step[n] = apply(inverse(d[n]), r[n]);
        for k in (0..n).rev() {
            step[k] = apply(inverse(d[k]), r[k] - apply(self.upper(k), step[k + 1]));
        }
        step
    }

    /// Solves `F(ω) = 0` by Newton's method with backtracking, from ω = 0
    /// (whose first step is the solution of the linear part).
    fn solve(&self) -> Result<Vec<DVec3>, Error> {
        let largest = |v: &[DVec3]| v.iter().map(|x| x.abs().max_element()).fold(0.0, f64::max);
        let mut omega = vec![DVec3::ZERO; self.segments() + 1];
        let mut residual = self.residual(&omega);
        for _ in 0..MAX_NEWTON_STEPS {
            let step = self.newton_step(&omega, &residual);
            if !step.iter().all(|s| s.is_finite()) {
                break;
            }
            let full: Vec<DVec3> = omega.iter().zip(&step).map(|(w, s)| *w + *s).collect();
            // Converged: the step is at rounding level, relative to the rates or,
            // for rates near zero (keys ~1e-300 apart), absolutely.
            if largest(&step) <= 8.0 * f64::EPSILON * largest(&full) + 1e-300 {
                return Ok(full);
            }
            let size = largest(&residual);
            let mut lambda = 1.0;
            loop {
                let trial: Vec<DVec3> = omega
                    .iter()
                    .zip(&step)
                    .map(|(w, s)| *w + *s * lambda)
                    .collect();
                let trial_residual = self.residual(&trial);
                if largest(&trial_residual) < size || lambda < 1.0 / 1024.0 {
                    omega = trial;
                    residual = trial_residual;
                    break;
                }
                lambda *= 0.5;
            }
        }
        Err(Error::Undefined {
            what: "the C² spline equations have no solution reachable from these keys (a rotation between \
                   neighbouring keys is too fast for their spacing); add keys or use Slerp",
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_and_closed_forms_agree_at_the_switch() {
        for f in [a, b, c, a_prime_over_theta, b_prime_over_theta] {
            let below = f(0.25 - 1e-12);
            let above = f(0.25 + 1e-12);
            assert!(
                (below - above).abs() < 1e-13 * below.abs().max(1.0),
                "{below} vs {above}"
            );
        }
        assert!((a(1e-9) - 0.5).abs() < 1e-17);
        assert!((b(0.0) - 1.0 / 6.0).abs() < 1e-17);
        assert!((c(0.0) - 1.0 / 12.0).abs() < 1e-17);
        assert!(
            (c(std::f64::consts::PI) - 1.0 / (std::f64::consts::PI * std::f64::consts::PI)).abs()
                < 1e-16
        );
    }

    #[test]
    fn series_tables_are_the_run_time_formulas() {
        let run_time = |k: u32, n: u32, extra: bool| {
            let fact: f64 = (1..=n).map(f64::from).product();
            if extra {
                (-1f64).powi(k as i32) * f64::from(2 * k) / fact
            } else {
                (-1f64).powi(k as i32) / fact
            }
        };
        for k in 0..TERMS as u32 {
            assert_eq!(
                A_SERIES[k as usize].to_bits(),
                run_time(k, 2 * k + 2, false).to_bits()
            );
            assert_eq!(
                B_SERIES[k as usize].to_bits(),
                run_time(k, 2 * k + 3, false).to_bits()
            );
            let j = k + 1;
            assert_eq!(
                A_PRIME_SERIES[k as usize].to_bits(),
                run_time(j, 2 * j + 2, true).to_bits()
            );
            assert_eq!(
                B_PRIME_SERIES[k as usize].to_bits(),
                run_time(j, 2 * j + 3, true).to_bits()
            );
        }
    }

    #[test]
    fn the_inverse_jacobian_inverts() {
        let theta = DVec3::new(0.7, -1.9, 0.4);
        let v = DVec3::new(0.3, 0.2, -0.5);
        assert!((jacobian(theta, jacobian_inverse(theta, v)) - v).length() < 1e-15);
    }
}

#[cfg(test)]
mod continuity_tests {
    use super::*;

    fn keys() -> (Vec<f64>, Vec<Rotation>) {
        let times = vec![0.0, 0.7, 1.5, 3.0, 3.2];
        let rotations = [
            [0.0, 0.0, 0.0],
            [0.3, 1.2, -0.4],
            [2.0, -0.5, 1.0],
            [-1.0, 2.5, 0.3],
            [-1.1, 2.4, 0.5],
        ]
        .iter()
        .map(|v| Rotation::from_rotation_vector(*v).unwrap())
        .collect();
        (times, rotations)
    }

    /// Body angular velocity and acceleration at the end of segment i (τ = Δ_i).
    fn end_of_segment(s: &RotationSpline, i: usize) -> (DVec3, DVec3) {
        let ([start, rho, end], d) = s.segments[i];
        let theta = hermite(start, rho, end, 1.0);
        let rate = hermite_rate(start, rho, end, 1.0) / d;
        let acc = hermite_acceleration(start, rho, end, 1.0) / (d * d);
        (
            jacobian(theta, rate),
            jacobian(theta, acc) + jacobian_rate_term(theta, rate),
        )
    }

    /// Body angular velocity and acceleration at the start of segment i.
    fn start_of_segment(s: &RotationSpline, i: usize) -> (DVec3, DVec3) {
        let ([start, rho, end], d) = s.segments[i];
        (
            hermite_rate(start, rho, end, 0.0) / d,
            hermite_acceleration(start, rho, end, 0.0) / (d * d),
        )
    }

    #[test]
    fn velocity_and_acceleration_are_continuous_at_inner_keys_and_acceleration_is_zero_at_the_ends()
    {
        let (times, rotations) = keys();
        let s = RotationSpline::new(times, rotations).unwrap();
        for i in 0..s.segments.len() - 1 {
            let (w_end, a_end) = end_of_segment(&s, i);
            let (w_start, a_start) = start_of_segment(&s, i + 1);
            assert!(
                (w_end - w_start).length() < 1e-13,
                "ω jumps at key {}: {w_end} vs {w_start}",
                i + 1
            );
            assert!(
                (a_end - a_start).length() < 1e-12,
                "α jumps at key {}: {a_end} vs {a_start}",
                i + 1
            );
        }
        assert!(start_of_segment(&s, 0).1.length() < 1e-13);
        let (_, a_last) = end_of_segment(&s, s.segments.len() - 1);
        assert!(a_last.length() < 1e-12, "{a_last}");
    }
}
