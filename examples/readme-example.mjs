// The README's example: the math module as a library, in plain node.
import { traceSphere, traceTriangle } from 'raylab';

const ray = { origin: { x: 0, y: 0, z: 5 }, direction: { x: 0, y: 0, z: -1 } };
const s = traceSphere(ray, { center: { x: 0, y: 0, z: 0 }, radius: 1 }, { method: 'textbook' });
console.log(`A = ${s.A}, B = ${s.B}, C = ${s.C}, B² − 4AC = ${s.discriminant}, t = ${s.t0} and ${s.t1}`);
const tri = { a: { x: -1, y: -1, z: 0 }, b: { x: 1, y: -1, z: 0 }, c: { x: 0, y: 1, z: 0 } };
const t = traceTriangle(ray, tri, { method: 'cramer' });
console.log(`triangle: hit ${t.hit} at t = ${t.t}, β = ${t.beta}, γ = ${t.gamma}, M = ${t.M}`);
const exact = traceSphere(ray, { center: { x: 0, y: 0, z: -1e9 }, radius: 1e-3 }, { method: 'exact' });
console.log(`a tiny sphere far away, exactly: hit ${exact.hit} at t = ${exact.t}`);
