// Everything a user's program can reach from the package's two entry points
// (types.test.mjs lists the .d.ts files tsc loads for this file).
export * from "rotations";
export * as inline from "rotations/inline";
export { default } from "rotations";
