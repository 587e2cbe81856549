// Typical mistakes, each of which must be a compile error under `tsc --strict`
// against the shipped .d.ts (types.test.mjs runs tsc with Node and bundler
// resolution and compares its diagnostics with the markers). A marker
// `// error TSnnnn: text` names the code tsc must report on that line and a
// part of its message; tsc must report nothing else. Never run.
import { Rotation, WasmArray, angularVelocities, convert, convertInto, composeQuaternions, composeQuaternionsInto, rotateVectors, slerpQuaternions, type Vec3 } from "rotations";
import { Rotation as InlineRotation } from "rotations/inline";
import { transformPoints, transformPointsInto } from "rotations";

const q64 = new Float64Array([0, 0, 0, 1]);
const q32 = new Float32Array([0, 0, 0, 1]);
const r = Rotation.identity();

// Names: formats, sequences, orders, layouts and element types are literal unions.
convert(q64, "quaternoin", "matrix"); // error TS2345: Argument of type '"quaternoin"' is not assignable to parameter of type 'Format'
convert(q64, "quaternion", "euler-ZZY"); // error TS2345: Argument of type '"euler-ZZY"' is not assignable to parameter of type 'Format'
convert(q64, "quaternion", "euler-XY"); // error TS2345: Argument of type '"euler-XY"' is not assignable to parameter of type 'Format'
Rotation.fromEuler("ZZY", [0, 0, 0]); // error TS2345: Argument of type '"ZZY"' is not assignable to parameter of type 'Sequence'
Rotation.fromEuler("XY", [0, 0, 0]); // error TS2345: Argument of type '"XY"' is not assignable to parameter of type 'Sequence'
InlineRotation.identity().toEuler("zyxz"); // error TS2345: Argument of type '"zyxz"' is not assignable to parameter of type 'Sequence'
Rotation.fromQuaternion([0, 0, 0, 1], { order: "zyxw" }); // error TS2322: Type '"zyxw"' is not assignable to type 'QuaternionOrder | undefined'
r.toMatrixArray("col-major"); // error TS2345: Argument of type '"col-major"' is not assignable to parameter of type 'MatrixLayout | undefined'
Rotation.fromDavenport([[0, 0, 1], [0, 1, 0], [1, 0, 0]], "fixed", [0, 0, 0]); // error TS2345: Argument of type '"fixed"' is not assignable to parameter of type 'DavenportOrder'
r.toDavenport([[0, 0, 1], [0, 1, 0]], "intrinsic"); // error TS2345: Source has 2 element(s) but target requires 3.
new WasmArray(4, "float16"); // error TS2345: Argument of type '"float16"' is not assignable to parameter of type 'ElementType'
convert(q64, "quaternion", "modified-rodriguez"); // error TS2345: Argument of type '"modified-rodriguez"' is not assignable to parameter of type 'Format'
convert(q64, "gibbs", "quaternion"); // error TS2345: Argument of type '"gibbs"' is not assignable to parameter of type 'Format'

// Element types: a Float32Array in gives a Float32Array out, and no other.
const f: Float32Array = convert(new Float64Array(4), "quaternion", "matrix"); // error TS2322: Type 'Float64Array<ArrayBuffer>' is not assignable to type 'Float32Array<ArrayBufferLike>'
const d: Float64Array = convert(new Float32Array(4), "quaternion", "matrix"); // error TS2322: Type 'Float32Array<ArrayBuffer>' is not assignable to type 'Float64Array<ArrayBufferLike>'
const w: Float64Array = new WasmArray(4, "float32").array; // error TS2322: Type 'Float32Array<ArrayBuffer>' is not assignable to type 'Float64Array<ArrayBufferLike>'
const v32: Float32Array = new WasmArray(4).array; // error TS2322: Type 'Float64Array<ArrayBuffer>' is not assignable to type 'Float32Array<ArrayBufferLike>'
const from32: WasmArray<"float64"> = WasmArray.from(q32); // error TS2322: Type 'WasmArray<"float32">' is not assignable to type 'WasmArray<"float64">'
composeQuaternions(q64, q32); // error TS2345: Argument of type 'Float32Array<ArrayBuffer>' is not assignable to parameter of type 'Float64Array<ArrayBuffer>'
rotateVectors(q32, new Float64Array(3)); // error TS2345: Argument of type 'Float64Array<ArrayBuffer>' is not assignable to parameter of type 'Float32Array<ArrayBuffer>'
convertInto(WasmArray.from(q64), "quaternion", new WasmArray(9, "float32"), "matrix"); // error TS2345: Argument of type 'WasmArray<"float32">' is not assignable to parameter of type 'WasmArray<"float64">'
composeQuaternionsInto(new WasmArray(4, "float32"), new WasmArray(4, "float32"), WasmArray.from(q64)); // error TS2345: Argument of type 'WasmArray<"float64">' is not assignable to parameter of type 'WasmArray<"float32">'
composeQuaternionsInto(new WasmArray(4, "float32"), new WasmArray(4, "float32"), new WasmArray(4)); // error TS2554: Expected 2 arguments, but got 1.
const single: WasmArray<"float32"> = new WasmArray(4); // error TS2554: Expected 2 arguments, but got 1.
convert(new WasmArray(4), "quaternion", "matrix"); // error TS2345: Argument of type 'WasmArray<"float64">' is not assignable to parameter of type 'FloatArray'
convert([0, 0, 0, 1], "quaternion", "matrix"); // error TS2345: Argument of type 'number[]' is not assignable to parameter of type 'FloatArray'

// Options and arguments.
convert(q64, "quaternion", "matrix", { degree: true }); // error TS2561: 'degree' does not exist in type 'ConvertOutOptions<Float64Array<ArrayBuffer>>'. Did you mean to write 'degrees'?
convert(q64, "quaternion", "matrix", { out: new Float32Array(9) }); // error TS2322: Type 'Float32Array<ArrayBuffer>' is not assignable to type 'Float64Array<ArrayBufferLike>'
composeQuaternions(q32, q32, { out: new Float64Array(4) }); // error TS2322: Type 'Float64Array<ArrayBuffer>' is not assignable to type 'Float32Array<ArrayBufferLike>'
rotateVectors(q32, q32, { into: q32 }); // error TS2353: 'into' does not exist in type 'OutOption<Float32Array<ArrayBuffer>>'
Rotation.fromEuler("ZYX", [90, 0, 0], { degress: true }); // error TS2561: 'degress' does not exist in type 'AngleOptions'. Did you mean to write 'degrees'?
slerpQuaternions(q64, q64); // error TS2554: Expected 3-4 arguments, but got 2.
r.compose(q64); // error TS2740: Type 'Float64Array<ArrayBuffer>' is missing the following properties from type 'Rotation'
angularVelocities(q64, [0, 1], { frame: "space" }); // error TS2322: Type '"space"' is not assignable to type 'VelocityFrame | undefined'
angularVelocities(q64); // error TS2554: Expected 2-3 arguments, but got 1.
angularVelocities(q64, [0, 1], { frames: "body" }); // error TS2561: 'frames' does not exist in type 'AngularVelocityOptions'. Did you mean to write 'frame'?

// 4×4 transforms: layouts and options are checked like the others.
Rotation.fromMatrix4(q64, { layout: "col-major" }); // error TS2820: Type '"col-major"' is not assignable to type 'MatrixLayout | undefined'. Did you mean '"column-major"'?
Rotation.fromMatrix4(q64, { translation: [1, 2, 3] }); // error TS2353: 'translation' does not exist in type 'Matrix4Options'
r.toMatrix4({ translate: [1, 2, 3] }); // error TS2353: 'translate' does not exist in type 'ToMatrix4Options'
convert(q64, "quaternion", "matrix4-col-major"); // error TS2345: Argument of type '"matrix4-col-major"' is not assignable to parameter of type 'Format'
const m4: Float32Array = r.toMatrix4(); // error TS2322: Type 'Float64Array<ArrayBuffer>' is not assignable to type 'Float32Array<ArrayBufferLike>'

// A Rotation is an immutable value with no public constructor.
new Rotation(); // error TS2673: Constructor of class 'Rotation' is private
r.x = 1; // error TS2540: Cannot assign to 'x' because it is a read-only property.
const v: Vec3 = r.apply([1, 0, 0]);
v[3]; // error TS2493: Tuple type 'Vec3' of length '3' has no element at index '3'.
r.toEuler("ZYX").sequence = "ZZY"; // error TS2322: Type '"ZZY"' is not assignable to type 'Sequence'.
const gibbs: Vec3 = r.toModifiedRodrigues(); gibbs[3]; // error TS2493: Tuple type 'Vec3' of length '3' has no element at index '3'.
Rotation.fromRodrigues([0, 0, 1], { degrees: true }); // error TS2554: Expected 1 arguments, but got 2.

export { f, d, w, v32, from32, single, m4 };

// Issue 13: look-at axis names, group names and axes are literal unions.
Rotation.lookAt([0, 0, -1], [0, 1, 0], { forwardAxis: "z" }); // error TS2322: Type '"z"' is not assignable to type 'BodyAxis | undefined'
Rotation.lookAt([0, 0, -1], [0, 1, 0], { forward: "+z" }); // error TS2353: 'forward' does not exist in type 'LookAtOptions'
Rotation.rotationGroup("Q"); // error TS2345: Argument of type '"Q"' is not assignable to parameter of type 'RotationGroupName'
Rotation.rotationGroup("D6", "W"); // error TS2345: Argument of type '"W"' is not assignable to parameter of type 'GroupAxis | undefined'
const group: Rotation = Rotation.rotationGroup("O"); // error TS2740: Type 'Rotation[]' is missing the following properties from type 'Rotation'
r.reduce(r); // error TS2345: Argument of type 'Rotation' is not assignable to parameter of type
const angle: string = r.swingTwist([0, 0, 1]).twistAngle; // error TS2322: Type 'number' is not assignable to type 'string'

export { group, angle };

// transformPoints (issue 15): one element type, literal layouts, checked options.
transformPoints(q64, q32); // error TS2345: Argument of type 'Float32Array<ArrayBuffer>' is not assignable to parameter of type 'Float64Array<ArrayBuffer>'
transformPoints(q64, q64, { layout: "col-major" }); // error TS2820: Type '"col-major"' is not assignable to type 'MatrixLayout | undefined'. Did you mean '"column-major"'?
const moved: Float32Array = transformPoints(q64, q64); // error TS2322: Type 'Float64Array<ArrayBuffer>' is not assignable to type 'Float32Array<ArrayBufferLike>'
transformPoints(q64, q64, { out: new Float32Array(3) }); // error TS2322: Type 'Float32Array<ArrayBuffer>' is not assignable to type 'Float64Array<ArrayBufferLike>'
transformPointsInto(WasmArray.from(q64), WasmArray.from(q64), new WasmArray(3, "float32")); // error TS2345: Argument of type 'WasmArray<"float32">' is not assignable to parameter of type 'WasmArray<"float64">'
transformPointsInto(WasmArray.from(q64), WasmArray.from(q64), new WasmArray(3), { out: q64 }); // error TS2353: 'out' does not exist in type 'TransformPointsLayout'
convert(q64, "translation-quaternion", "dual-quaternions"); // error TS2345: Argument of type '"dual-quaternions"' is not assignable to parameter of type 'Format'
convert(q64, "exp-coordinates", "matrix4"); // error TS2345: Argument of type '"exp-coordinates"' is not assignable to parameter of type 'Format'

// Issue 15: rigid transforms. Options are checked; values are immutable.
import { RigidTransform } from "rotations";
const tf = RigidTransform.identity();
RigidTransform.fromMatrix4(q64, { layout: "col-major" }); // error TS2820: Type '"col-major"' is not assignable to type 'MatrixLayout | undefined'. Did you mean '"column-major"'?
tf.toMatrix4({ translation: [1, 2, 3] }); // error TS2353: 'translation' does not exist in type 'Matrix4LayoutOptions'
tf.toDualQuaternion({ order: "zyxw" }); // error TS2322: Type '"zyxw"' is not assignable to type 'QuaternionOrder | undefined'
tf.equals(tf, 1e-9); // error TS2559: Type '1e-9' has no properties in common with type 'RigidEqualsOptions'
tf.equals(tf, { tolerance: 1e-9 }); // error TS2353: 'tolerance' does not exist in type 'RigidEqualsOptions'
RigidTransform.fromComponents([1, 2, 3], [0, 0, 0, 1]); // error TS2740: Type 'number[]' is missing the following properties from type 'Rotation'
tf.compose(r); // error TS2345: Argument of type 'Rotation' is not assignable to parameter of type 'RigidTransform'
new RigidTransform(); // error TS2673: Constructor of class 'RigidTransform' is private
tf.translation = [1, 2, 3]; // error TS2540: Cannot assign to 'translation' because it is a read-only property.
tf.translation[3]; // error TS2493: Tuple type 'Vec3' of length '3' has no element at index '3'.
tf.free(); // error TS2339: Property 'free' does not exist on type 'RigidTransform'
