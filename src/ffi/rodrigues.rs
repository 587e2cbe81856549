//! Exports of modified Rodrigues parameters and Rodrigues (Gibbs) vectors:
//! three numbers in, the rotation's x, y, z, w (or the three numbers of its
//! parameters) to the scratch area, a status out.

use wasm_bindgen::prelude::*;

use super::rotation::{held, put_result};
use super::scratch::write;
use super::status::{fail, DONE};
use crate::Rotation;

/// From modified Rodrigues parameters `axis · tan(θ/4)` (any finite length).
#[wasm_bindgen]
pub fn rotation_from_modified_rodrigues(x: f64, y: f64, z: f64) -> u32 {
    put_result(Rotation::from_modified_rodrigues([x, y, z]))
}

/// The modified Rodrigues parameters (|p| ≤ 1) to the scratch area.
#[wasm_bindgen]
pub fn rotation_to_modified_rodrigues(x: f64, y: f64, z: f64, w: f64) {
    write(&held(x, y, z, w).to_modified_rodrigues());
}

/// From a Rodrigues (Gibbs) vector `axis · tan(θ/2)` (any finite length).
#[wasm_bindgen]
pub fn rotation_from_rodrigues(x: f64, y: f64, z: f64) -> u32 {
    put_result(Rotation::from_rodrigues([x, y, z]))
}

/// The Rodrigues vector to the scratch area, or the kept error (a half turn).
#[wasm_bindgen]
pub fn rotation_to_rodrigues(x: f64, y: f64, z: f64, w: f64) -> u32 {
    match held(x, y, z, w).to_rodrigues() {
        Ok(g) => {
            write(&g);
            DONE
        }
        Err(e) => fail(e),
    }
}
