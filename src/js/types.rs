//! TypeScript declarations of the plain value types used by the API.

use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const TYPES: &'static str = r#"
/** Three numbers x, y, z. */
export type Vec3 = [number, number, number];
/** A quaternion, Hamilton convention (ij = k), w the scalar part. */
export type Quaternion = { w: number; x: number; y: number; z: number };
/** A 3×3 matrix as three rows; it acts on column vectors (v' = R v). */
export type Matrix3 = [Vec3, Vec3, Vec3];
/** A unit axis and an angle about it (right-hand rule). */
export type AxisAngle = { axis: Vec3; angle: number };
/** Euler angles in a sequence ("ZYX" intrinsic, "xyz" extrinsic), with the gimbal-lock flag. */
export type Euler = { sequence: string; angles: Vec3; gimbalLock: boolean };
"#;
