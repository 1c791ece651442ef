// Formulas are typeset once, with KaTeX, from fixed TeX strings in this
// folder (never from user text); only the number slots beside them change.
// This module runs KaTeX in the browser under `npm run dev`; a build typesets
// every tex('…') literal in node instead and swaps this module for a small DOM
// builder (build/plugins.ts, katexAtBuildTime), so KaTeX's JavaScript never
// ships. Every call must therefore pass a string literal.

import katex from 'katex';
import 'katex/dist/katex.min.css';
import { h } from './dom';

export function tex(src: string, display = false): HTMLSpanElement {
  const el = h('span', { class: display ? 'tex tex-display' : 'tex' });
  katex.render(src, el, { throwOnError: false, displayMode: display, output: 'htmlAndMathml' });
  return el;
}
