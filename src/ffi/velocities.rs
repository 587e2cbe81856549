//! Exports for angular velocities from recorded orientation samples.

use wasm_bindgen::prelude::*;

use super::memory::put_groups;
use super::status::fail;
use crate::format::element_count;
use crate::{angular_velocities, VelocityFrame};

/// The frame of a code from [`parse_velocity_frame`].
fn frame(code: u32) -> VelocityFrame {
    if code == 1 {
        VelocityFrame::Body
    } else {
        VelocityFrame::World
    }
}

/// 0 for `"world"`, 1 for `"body"`, or −1 (error kept).
#[wasm_bindgen]
pub fn parse_velocity_frame(name: &str) -> i32 {
    match VelocityFrame::parse(name) {
        Ok(VelocityFrame::World) => 0,
        Ok(VelocityFrame::Body) => 1,
        Err(e) => {
            fail(e);
            -1
        }
    }
}

/// The angular velocity of each interval between x,y,z,w `quaternions`
/// (4 numbers each) at `times`, in the frame of `frame_code`: 3 numbers per
/// interval to the result buffer.
#[wasm_bindgen]
pub fn angular_velocities_of(quaternions: &[f64], times: &[f64], frame_code: u32) -> u32 {
    let result = element_count("quaternions", quaternions.len(), 4, || {
        "a quaternion (x,y,z,w)".to_owned()
    })
    .and_then(|_| angular_velocities(quaternions.as_chunks::<4>().0, times, frame(frame_code)));
    match result {
        Ok(v) => put_groups(v.len(), v.into_iter()),
        Err(e) => fail(e),
    }
}
