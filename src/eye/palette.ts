// The eye's colours, shared by the renderer (render.ts) and the panel's
// legend (src/panels/eyePanel.ts), so the legend shows the very colours the
// pixels have. The page's Okabe–Ito palette (src/scene/view.ts): the sphere
// blue, α vermilion, β sky blue, γ bluish green; magenta is in no shading, so
// a wrong pixel cannot be mistaken for one.

export type RGB = readonly [number, number, number];

export const BACKGROUND: RGB = [228, 225, 218];
export const SPHERE: RGB = [40, 140, 210];
export const ALPHA: RGB = [0xd5, 0x5e, 0x00];
export const BETA: RGB = [0x56, 0xb4, 0xe9];
export const GAMMA: RGB = [0x00, 0x9e, 0x73];
export const WRONG: RGB = [255, 0, 255];
/** Light that reaches every surface (so unlit and shadowed parts keep their shape). */
export const AMBIENT = 0.25;
/** The triangle's brightness in shadow or facing away from the light (it is not Lambert-shaded: its colours are β and γ). */
export const TRIANGLE_DARK = 0.4;
