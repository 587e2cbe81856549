// Test-only (not README code): the README says Rotations from either entry
// work together. Node's entry ("rotations", the node export) and the inline
// entry ("rotations/inline") in one process.
import assert from "node:assert/strict";
import { Rotation as FromNode } from "rotations";
import { Rotation as FromInline } from "rotations/inline";

const a = FromNode.fromEuler("ZYX", [90, 0, 0], { degrees: true });
const b = FromInline.fromAxisAngle([0, 0, 1], 90, { degrees: true });
assert.ok(b instanceof FromNode, "one Rotation class behind both entries");
assert.ok(a.equals(b) && b.equals(a));
assert.ok(a.compose(b).equals(FromNode.fromAxisAngle([0, 0, 1], 180, { degrees: true })));
assert.deepEqual(b.toQuaternion(), a.toQuaternion());
