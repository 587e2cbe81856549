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
/**
 * Euler angles in a sequence ("ZYX" intrinsic, "xyz" extrinsic), with the gimbal-lock flag and
 * the distance of the middle angle from the nearest singular value (same unit as the angles).
 */
export type Euler = { sequence: string; angles: Vec3; gimbalLock: boolean; lockDistance: number };
/** The errors the library throws are TypeError or RangeError with these extra fields. */
export type RotationsErrorFields = {
  /** A stable name of the kind of error, e.g. "not-orthogonal", "not-a-rotation", "unknown-sequence". */
  code: string;
  /** For an error in one element of a batch, that element's index. */
  index?: number;
};
"#;
