//! Keyframe tracks for the JS `Slerp` and `RotationSpline` classes: the
//! core objects live here, behind wasm-bindgen handles that the TypeScript
//! classes own (collected with them, or released early by `free()`).

use wasm_bindgen::prelude::*;

use super::fitting::rotations_of;
use super::memory::put_groups;
use super::rotation::put_result;
use super::scratch::write;
use super::status::{fail, DONE};
use crate::{Error, KeyframeSlerp, QuaternionOrder, Rotation, RotationSpline};

/// Keeps `error` and returns no track.
fn failed<T>(error: Error) -> Option<T> {
    fail(error);
    None
}

/// Rotations as x,y,z,w numbers to the result buffer.
fn put_rotations(result: Result<Vec<Rotation>, Error>) -> u32 {
    match result {
        Ok(r) => put_groups(
            r.len(),
            r.iter()
                .map(|r| r.to_quaternion_array(QuaternionOrder::Xyzw)),
        ),
        Err(e) => fail(e),
    }
}

/// A vector to the scratch area.
fn put_vector(result: Result<[f64; 3], Error>) -> u32 {
    match result {
        Ok(v) => {
            write(&v);
            DONE
        }
        Err(e) => fail(e),
    }
}

/// Piecewise slerp through keyframes.
#[wasm_bindgen]
pub struct SlerpTrack {
    inner: KeyframeSlerp,
}

#[wasm_bindgen]
impl SlerpTrack {
    /// A track through `quaternions` (x,y,z,w each) at `times`, or nothing
    /// (error kept).
    pub fn create(times: &[f64], quaternions: &[f64]) -> Option<SlerpTrack> {
        match rotations_of("quaternions", quaternions)
            .and_then(|r| KeyframeSlerp::new(times.to_vec(), r))
        {
            Ok(inner) => Some(SlerpTrack { inner }),
            Err(e) => failed(e),
        }
    }

    /// The rotation at `t` to the scratch area.
    pub fn at(&self, t: f64) -> u32 {
        put_result(self.inner.at(t))
    }

    /// The rotations at `times` to the result buffer.
    pub fn sample(&self, times: &[f64]) -> u32 {
        put_rotations(self.inner.sample(times))
    }
}

/// A C² rotation spline through keyframes.
#[wasm_bindgen]
pub struct SplineTrack {
    inner: RotationSpline,
}

#[wasm_bindgen]
impl SplineTrack {
    /// A spline through `rotations` (x,y,z,w each) at `times`, or nothing
    /// (error kept).
    pub fn create(times: &[f64], rotations: &[f64]) -> Option<SplineTrack> {
        match rotations_of("rotations", rotations)
            .and_then(|r| RotationSpline::new(times.to_vec(), r))
        {
            Ok(inner) => Some(SplineTrack { inner }),
            Err(e) => failed(e),
        }
    }

    /// The rotation at `t` to the scratch area.
    pub fn at(&self, t: f64) -> u32 {
        put_result(self.inner.at(t))
    }

    /// The rotations at `times` to the result buffer.
    pub fn sample(&self, times: &[f64]) -> u32 {
        put_rotations(self.inner.sample(times))
    }

    /// The angular velocity at `t` to the scratch area.
    pub fn angular_velocity(&self, t: f64) -> u32 {
        put_vector(self.inner.angular_velocity(t))
    }

    /// The angular velocities at `times` (3 numbers each) to the result buffer.
    pub fn angular_velocities(&self, times: &[f64]) -> u32 {
        match self.inner.angular_velocities(times) {
            Ok(v) => put_groups(v.len(), v.into_iter()),
            Err(e) => fail(e),
        }
    }

    /// The angular acceleration at `t` to the scratch area.
    pub fn angular_acceleration(&self, t: f64) -> u32 {
        put_vector(self.inner.angular_acceleration(t))
    }
}
