// The plain JS loops the batch API is measured against: a hand-written loop over
// typed arrays with the straightforward correct formulas (unit quaternions in;
// Shepperd's branch for matrix -> quaternion; slerp with the shortest-path flip and
// a lerp fallback when nearly equal; asin for the pitch), no validation.
//
// node.mjs imports this module twice, as plain.mjs?f64 and plain.mjs?f32: two
// module instances, so the Float64Array loops and the Float32Array loops are
// different functions and V8 specialises each on one array type (one function
// called with both would turn every array access polymorphic and slow both).
//
// The loops used to be closures over the arrays, created again for every size; V8
// then stops specialising on the closure's context, and quaternion -> matrix ran
// at 8.2 ns instead of 4.1 in a standalone run: a handicap for the peers. Each loop
// is a top-level function of its arrays, as a user would write it.

export const T = 0.3; // slerp parameter

export function plainQuaternionsToMatrices(q, o, n) {
  for (let i = 0; i < n; i++) {
    const x = q[4 * i], y = q[4 * i + 1], z = q[4 * i + 2], w = q[4 * i + 3], j = 9 * i;
    const x2 = x + x, y2 = y + y, z2 = z + z;
    const xx = x * x2, xy = x * y2, xz = x * z2, yy = y * y2, yz = y * z2, zz = z * z2;
    const wx = w * x2, wy = w * y2, wz = w * z2;
    o[j] = 1 - (yy + zz); o[j + 1] = xy - wz; o[j + 2] = xz + wy;
    o[j + 3] = xy + wz; o[j + 4] = 1 - (xx + zz); o[j + 5] = yz - wx;
    o[j + 6] = xz - wy; o[j + 7] = yz + wx; o[j + 8] = 1 - (xx + yy);
  }
  return o;
}
export function plainMatricesToQuaternions(m, o, n) {
  for (let i = 0; i < n; i++) {
    const j = 9 * i;
    const m00 = m[j], m01 = m[j + 1], m02 = m[j + 2], m10 = m[j + 3], m11 = m[j + 4];
    const m12 = m[j + 5], m20 = m[j + 6], m21 = m[j + 7], m22 = m[j + 8];
    const tr = m00 + m11 + m22;
    let x, y, z, w;
    if (tr > 0) {
      const s = 0.5 / Math.sqrt(tr + 1);
      w = 0.25 / s; x = (m21 - m12) * s; y = (m02 - m20) * s; z = (m10 - m01) * s;
    } else if (m00 > m11 && m00 > m22) {
      const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
      w = (m21 - m12) / s; x = 0.25 * s; y = (m01 + m10) / s; z = (m02 + m20) / s;
    } else if (m11 > m22) {
      const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
      w = (m02 - m20) / s; x = (m01 + m10) / s; y = 0.25 * s; z = (m12 + m21) / s;
    } else {
      const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
      w = (m10 - m01) / s; x = (m02 + m20) / s; y = (m12 + m21) / s; z = 0.25 * s;
    }
    o[4 * i] = x; o[4 * i + 1] = y; o[4 * i + 2] = z; o[4 * i + 3] = w;
  }
  return o;
}
export function plainCompose(q, q2, o, n) {
  for (let i = 0; i < n; i++) {
    const j = 4 * i;
    const ax = q[j], ay = q[j + 1], az = q[j + 2], aw = q[j + 3];
    const bx = q2[j], by = q2[j + 1], bz = q2[j + 2], bw = q2[j + 3];
    o[j] = aw * bx + ax * bw + ay * bz - az * by;
    o[j + 1] = aw * by - ax * bz + ay * bw + az * bx;
    o[j + 2] = aw * bz + ax * by - ay * bx + az * bw;
    o[j + 3] = aw * bw - ax * bx - ay * by - az * bz;
  }
  return o;
}
export function plainRotate(q, v, o, n) {
  for (let i = 0; i < n; i++) {
    const x = q[4 * i], y = q[4 * i + 1], z = q[4 * i + 2], w = q[4 * i + 3];
    const vx = v[3 * i], vy = v[3 * i + 1], vz = v[3 * i + 2];
    const tx = 2 * (y * vz - z * vy), ty = 2 * (z * vx - x * vz), tz = 2 * (x * vy - y * vx);
    o[3 * i] = vx + w * tx + (y * tz - z * ty);
    o[3 * i + 1] = vy + w * ty + (z * tx - x * tz);
    o[3 * i + 2] = vz + w * tz + (x * ty - y * tx);
  }
  return o;
}
export function plainSlerp(q, q2, o, n) {
  for (let i = 0; i < n; i++) {
    const j = 4 * i;
    const ax = q[j], ay = q[j + 1], az = q[j + 2], aw = q[j + 3];
    let bx = q2[j], by = q2[j + 1], bz = q2[j + 2], bw = q2[j + 3];
    let dot = ax * bx + ay * by + az * bz + aw * bw;
    if (dot < 0) { dot = -dot; bx = -bx; by = -by; bz = -bz; bw = -bw; }
    let s0, s1;
    if (dot > 0.9995) {
      s0 = 1 - T; s1 = T;
    } else {
      const omega = Math.acos(dot), sin = Math.sin(omega);
      s0 = Math.sin((1 - T) * omega) / sin; s1 = Math.sin(T * omega) / sin;
    }
    let x = s0 * ax + s1 * bx, y = s0 * ay + s1 * by, z = s0 * az + s1 * bz, w = s0 * aw + s1 * bw;
    const inv = 1 / Math.sqrt(x * x + y * y + z * z + w * w);
    o[j] = x * inv; o[j + 1] = y * inv; o[j + 2] = z * inv; o[j + 3] = w * inv;
  }
  return o;
}
export function plainEulerToQuaternions(e, o, n) {
  for (let i = 0; i < n; i++) {
    const a = 0.5 * e[3 * i], b = 0.5 * e[3 * i + 1], c = 0.5 * e[3 * i + 2];
    const ca = Math.cos(a), sa = Math.sin(a), cb = Math.cos(b), sb = Math.sin(b);
    const cc = Math.cos(c), sc = Math.sin(c);
    // qz(a) qy(b) qx(c)
    o[4 * i] = ca * cb * sc - sa * sb * cc;
    o[4 * i + 1] = ca * sb * cc + sa * cb * sc;
    o[4 * i + 2] = sa * cb * cc - ca * sb * sc;
    o[4 * i + 3] = ca * cb * cc + sa * sb * sc;
  }
  return o;
}
export function plainQuaternionsToEuler(q, o, n) {
  for (let i = 0; i < n; i++) {
    const x = q[4 * i], y = q[4 * i + 1], z = q[4 * i + 2], w = q[4 * i + 3];
    const sinb = 2 * (w * y - x * z);
    o[3 * i] = Math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
    o[3 * i + 1] = Math.asin(sinb > 1 ? 1 : sinb < -1 ? -1 : sinb);
    o[3 * i + 2] = Math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  }
  return o;
}
export function plainTransformPoints(m4, v, o, n) {
  // Column-major affine 4×4 (three.js Matrix4.elements): p' = M[0..3][0..3]·p + M[0..3][3].
  for (let i = 0; i < n; i++) {
    const j = 16 * i, x = v[3 * i], y = v[3 * i + 1], z = v[3 * i + 2];
    o[3 * i] = m4[j] * x + m4[j + 4] * y + m4[j + 8] * z + m4[j + 12];
    o[3 * i + 1] = m4[j + 1] * x + m4[j + 5] * y + m4[j + 9] * z + m4[j + 13];
    o[3 * i + 2] = m4[j + 2] * x + m4[j + 6] * y + m4[j + 10] * z + m4[j + 14];
  }
  return o;
}
