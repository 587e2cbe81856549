//! Exports for means, random rotations, vector alignment and recorded
//! sequences.

use wasm_bindgen::prelude::*;

use super::memory::put_groups;
use super::numbers::{seed_of, whole_number};
use super::rotation::{put, put_result};
use super::scratch::write;
use super::status::{fail, DONE};
use crate::format::element_count;
use crate::{Error, QuaternionOrder, RandomRotations, Rotation};

/// Rotations given as flat x,y,z,w numbers (4 per rotation), each
/// normalised; errors name the element.
pub fn rotations_of(argument: &'static str, flat: &[f64]) -> Result<Vec<Rotation>, Error> {
    let count = element_count(argument, flat.len(), 4, || {
        "a quaternion (x,y,z,w)".to_owned()
    })?;
    let mut rotations = crate::allocation::reserved(count)?;
    for (i, q) in flat.as_chunks::<4>().0.iter().enumerate() {
        rotations.push(
            Rotation::from_quaternion_array(*q, QuaternionOrder::Xyzw)
                .map_err(|e| e.at_index(i))?,
        );
    }
    Ok(rotations)
}

/// Vectors given as flat x,y,z numbers (3 per vector).
fn vectors_of<'a>(argument: &'static str, flat: &'a [f64]) -> Result<&'a [[f64; 3]], Error> {
    element_count(argument, flat.len(), 3, || "a vector (x,y,z)".to_owned())?;
    Ok(flat.as_chunks::<3>().0)
}

/// Markley's weighted mean of flat x,y,z,w rotations.
#[wasm_bindgen]
pub fn rotation_mean(rotations: &[f64], weights: &[f64], weighted: u32) -> u32 {
    put_result(
        rotations_of("rotations", rotations)
            .and_then(|r| Rotation::mean(&r, (weighted != 0).then_some(weights))),
    )
}

/// The best rotation mapping vectors `a` onto `b`: its quaternion, then the
/// RMS residual, to the scratch area.
#[wasm_bindgen]
pub fn rotation_align_vectors(a: &[f64], b: &[f64], weights: &[f64], weighted: u32) -> u32 {
    let fit = vectors_of("a", a).and_then(|a| {
        let b = vectors_of("b", b)?;
        Rotation::align_vectors(a, b, (weighted != 0).then_some(weights))
    });
    match fit {
        Ok(fit) => {
            put(&fit.rotation);
            let q = fit.rotation.to_quaternion_array(QuaternionOrder::Xyzw);
            write(&[q[0], q[1], q[2], q[3], fit.rms]);
            DONE
        }
        Err(e) => fail(e),
    }
}

/// `count` uniformly random x,y,z,w quaternions to the result buffer.
#[wasm_bindgen]
pub fn random_quaternions(count: f64, seed: f64) -> u32 {
    let checked = whole_number("count", count, 16777216.0).and_then(|n| Ok((n, seed_of(seed)?)));
    match checked {
        Ok((n, seed)) => put_groups(
            n as usize,
            RandomRotations::new(seed).map(|r| r.to_quaternion_array(QuaternionOrder::Xyzw)),
        ),
        Err(e) => fail(e),
    }
}
