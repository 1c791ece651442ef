// Placeholder wiring: the explainer page arrives with the page issue. It
// already traces the default scene with the math module, so the build
// exercises the real import graph.
import { traceSphere } from './math';

const trace = traceSphere(
  { origin: { x: 0, y: 0, z: 5 }, direction: { x: 0, y: 0, z: -1 } },
  { center: { x: 0, y: 0, z: 0 }, radius: 1 },
);
const p = document.createElement('p');
p.textContent = `Default scene: the ray meets the unit sphere at t = ${trace.t}.`;
document.getElementById('app')?.append(p);
