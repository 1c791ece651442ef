// Build plugins shared by the page, single-file and deck builds.
import type { Plugin } from 'vite';

/**
 * KaTeX's CSS offers each font as woff2, woff and ttf; every browser raylab
 * supports reads woff2, so the other two are dropped (a third of the size,
 * and what lets the single-file build inline its fonts under 1.5 MB).
 */
export function katexWoff2Only(): Plugin {
  return {
    name: 'raylab-katex-woff2-only',
    enforce: 'pre',
    transform(code, id) {
      if (!/katex(\.min)?\.css/.test(id)) return null;
      return code.replace(/,url\([^)]*?\.woff\) format\("woff"\)|,url\([^)]*?\.ttf\) format\("truetype"\)/g, '');
    },
  };
}

/** The Content-Security-Policy of the served page: everything from its own origin, nothing inline. */
export const CSP_SERVED = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self'",
  "img-src 'self' data: blob:",
  "font-src 'self' data:",
  "connect-src 'self'",
  "worker-src 'self' blob:",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');

/**
 * Adds the CSP as a <meta> tag to the built page (not in dev, where Vite
 * injects styles inline). With `hashes`, for the single-file build, the inline
 * <script> and <style> blocks are allowed by their SHA-256 hashes instead of
 * 'self', computed after the single-file plugin has inlined them.
 */
export function contentSecurityPolicy(options: { hashes?: boolean; pages?: string[] } = {}): Plugin {
  const pages = options.pages ?? ['index.html'];
  let outDir = 'dist';
  return {
    name: 'raylab-csp',
    apply: 'build',
    enforce: 'post',
    configResolved(c) {
      outDir = c.build.outDir;
    },
    transformIndexHtml: {
      order: 'post',
      handler(html, ctx) {
        if (options.hashes || !pages.some((p) => ctx.filename.endsWith(p))) return html;
        return html.replace(
          '<head>',
          `<head>\n    <meta http-equiv="Content-Security-Policy" content="${CSP_SERVED}" />`,
        );
      },
    },
    async closeBundle() {
      if (!options.hashes) return;
      const { readFile, writeFile } = await import('node:fs/promises');
      const { createHash } = await import('node:crypto');
      const { join } = await import('node:path');
      for (const page of pages) {
        const file = join(outDir, page);
        let html: string;
        try {
          html = await readFile(file, 'utf8');
        } catch {
          continue; // this pass did not build that page
        }
        if (html.includes('Content-Security-Policy')) continue;
        const hash = (s: string) => `'sha256-${createHash('sha256').update(s, 'utf8').digest('base64')}'`;
        const scripts = [...html.matchAll(/<script\b[^>]*>([\s\S]*?)<\/script>/g)].map((m) => hash(m[1]));
        const styles = [...html.matchAll(/<style\b[^>]*>([\s\S]*?)<\/style>/g)].map((m) => hash(m[1]));
        const csp = [
          "default-src 'none'",
          `script-src ${scripts.join(' ')}`,
          `style-src ${styles.join(' ')}`,
          'img-src data: blob:',
          'font-src data:',
          'worker-src blob:',
          "object-src 'none'",
          "base-uri 'none'",
          "form-action 'none'",
        ].join('; ');
        html = html.replace('<head>', `<head>\n    <meta http-equiv="Content-Security-Policy" content="${csp}" />`);
        await writeFile(file, html);
      }
    },
  };
}

/**
 * Formulas typeset at build time. Every `tex('…', display?)` call in src/
 * passes a literal; in a build this plugin runs KaTeX in node on each literal,
 * records the DOM KaTeX would create (through a stand-in `document` that logs
 * elements, classes, styles and attributes) and replaces the call's string
 * with that tree; src/panels/tex.ts is swapped for a builder that makes the
 * same elements with DOM calls (styles through CSSOM, so a strict CSP allows
 * them). KaTeX's JavaScript then never ships — 75 KB gzipped before first
 * render — while its CSS and fonts do. `npm run dev` keeps runtime KaTeX.
 */
export function katexAtBuildTime(): Plugin {
  let renderTree: ((src: string, display: boolean) => unknown) | null = null;
  const literal = /(^|[^\w.$])tex\(\s*('(?:[^'\\\n]|\\.)*')\s*(?:,\s*(true|false)\s*)?,?\s*\)/g;
  const oneCall = /(^|[^\w.$])tex\(/;
  const anyCall = new RegExp(oneCall.source, 'g');
  return {
    name: 'raylab-katex-at-build-time',
    enforce: 'pre',
    apply: 'build',
    async buildStart() {
      const katex = (await import('katex')).default as unknown as {
        __renderToDomTree(src: string, o: object): { toNode(): unknown };
      };
      renderTree = (src, display) => {
        const g = globalThis as unknown as { document?: unknown };
        const saved = g.document;
        g.document = recordingDocument();
        try {
          const node = katex
            .__renderToDomTree(src, { throwOnError: true, displayMode: display, output: 'htmlAndMathml' })
            .toNode();
          return serialise(node as Rec);
        } finally {
          g.document = saved;
        }
      };
    },
    load(id) {
      if (!/[\\/]src[\\/]panels[\\/]tex\.ts$/.test(id)) return null;
      return TEX_BUILDER;
    },
    transform(code, id) {
      if (!/[\\/]src[\\/].*\.ts$/.test(id) || /[\\/]src[\\/]panels[\\/]tex\.ts$/.test(id)) return null;
      if (!oneCall.test(code)) return null;
      const out = code.replace(literal, (_m, pre: string, lit: string, disp: string | undefined) => {
        const src = new Function(`return ${lit}`)() as string;
        const display = disp === 'true';
        return `${pre}tex(${JSON.stringify(renderTree!(src, display))}, ${display})`;
      });
      // Every call must have been a literal: a variable would reach the builder as a string.
      const left = [...out.matchAll(anyCall)].filter((m) => !/^\s*\[/.test(out.slice(m.index + m[0].length)));
      if (left.length) this.error(`tex() needs a string literal (typeset at build time) in ${id}`);
      return { code: out, map: null };
    },
  };
}

interface Rec {
  tag?: string;
  ns?: string;
  className?: string;
  style?: Record<string, string>;
  attrs?: Record<string, string>;
  children?: Rec[];
  text?: string;
  frag?: boolean;
}

const SVG_NS = 'http://www.w3.org/2000/svg';
const MATHML_NS = 'http://www.w3.org/1998/Math/MathML';

/** The few document methods KaTeX's toNode() calls, recording instead of building. */
function recordingDocument() {
  const el = (
    tag: string,
    ns?: string,
  ): Rec & { setAttribute(k: string, v: string): void; appendChild(c: Rec): Rec } => ({
    tag,
    ns,
    className: '',
    style: {},
    attrs: {},
    children: [],
    setAttribute(k: string, v: string) {
      this.attrs![k] = String(v);
    },
    appendChild(c: Rec) {
      if (c.frag) this.children!.push(...c.children!);
      else this.children!.push(c);
      return c;
    },
  });
  return {
    compatMode: 'CSS1Compat',
    createElement: (tag: string) => el(tag),
    createElementNS: (ns: string, tag: string) => el(tag, ns),
    createTextNode: (text: string) => ({ text }),
    createDocumentFragment: () => ({ ...el('#frag'), frag: true }),
  };
}

/** A recorded node as compact JSON: text, or [tag, ns (0 html, 1 svg, 2 mathml), class, style, attrs, ...children]. */
function serialise(n: Rec): unknown {
  if (n.text !== undefined) return n.text;
  const style = Object.fromEntries(Object.entries(n.style ?? {}).filter(([, v]) => v !== undefined && v !== ''));
  return [
    n.tag,
    n.ns === SVG_NS ? 1 : n.ns === MATHML_NS ? 2 : 0,
    n.className ?? '',
    Object.keys(style).length ? style : 0,
    Object.keys(n.attrs ?? {}).length ? n.attrs : 0,
    ...(n.children ?? []).map(serialise),
  ];
}

/** src/panels/tex.ts in a build: the typeset tree in, DOM out (no markup parsed, no inline style attributes). */
const TEX_BUILDER = `
import 'katex/dist/katex.min.css';
import { h } from './dom';
const NS = [null, '${SVG_NS}', '${MATHML_NS}'];
function build(n) {
  if (typeof n === 'string') return document.createTextNode(n);
  const [tag, ns, cls, style, attrs, ...kids] = n;
  const el = ns ? document.createElementNS(NS[ns], tag) : document.createElement(tag);
  if (cls) el.setAttribute('class', cls);
  if (style) for (const k in style) el.style[k] = style[k];
  if (attrs) for (const k in attrs) el.setAttribute(k, attrs[k]);
  for (const k of kids) el.appendChild(build(k));
  return el;
}
export function tex(tree, display = false) {
  const el = h('span', { class: display ? 'tex tex-display' : 'tex' });
  el.appendChild(build(tree));
  return el;
}
`;
