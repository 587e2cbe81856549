// The public API, the same from every entry point.
export { Rotation } from "./rotation.js";
export { RigidTransform } from "./rigid.js";
export type { Matrix4LayoutOptions, DualQuaternionOptions, RigidComponents, RigidEqualsOptions, RigidTransformJSON } from "./rigid.js";
export { Slerp, RotationSpline } from "./keyframes.js";
export {
  convert,
  composeQuaternions,
  rotateVectors,
  slerpQuaternions,
  continuousQuaternions,
  unwrapEulerAngles,
} from "./batch.js";
export { WasmArray, convertInto, composeQuaternionsInto, rotateVectorsInto, slerpQuaternionsInto } from "./wasm-array.js";
export type { ArrayOf } from "./wasm-array.js";
export { transformPoints, transformPointsInto } from "./transform-points.js";
export type { TransformPointsLayout, TransformPointsOptions } from "./transform-points.js";
export { alignVectors, randomQuaternions } from "./fitting.js";
export { angularVelocities } from "./velocities.js";
export type { VelocityFrame, AngularVelocityOptions } from "./velocities.js";
export type { RotationsErrorFields } from "./errors.js";
export type {
  Vec3,
  Vec3Like,
  Quaternion,
  QuaternionLike,
  Matrix3,
  AxisAngle,
  Euler,
  Davenport,
  DavenportAxes,
  DavenportOrder,
  Sequence,
  IntrinsicSequence,
  ExtrinsicSequence,
  Format,
  QuaternionOrder,
  MatrixLayout,
  ElementType,
  FloatArray,
  AngleOptions,
  MatrixOptions,
  Matrix4Options,
  ToMatrix4Options,
  ConvertOptions,
  ConvertOutOptions,
  OutOption,
  OutputArray,
  BodyAxis,
  LookAtOptions,
  RotationGroupName,
  GroupAxis,
} from "./types.js";
export { init, initSync } from "./init.js";
