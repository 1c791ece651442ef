// The build-time typesetting plugin: literals become KaTeX's recorded DOM tree
// (classes, styles, SVG and MathML included), anything else stops the build.
import { describe, expect, test } from 'vitest';
import { katexAtBuildTime } from '../../build/plugins';

type Hook = (this: { error(m: string): never }, code: string, id: string) => { code: string } | null;

async function plugin() {
  const p = katexAtBuildTime();
  await (p.buildStart as unknown as () => Promise<void>).call({});
  const ctx = {
    error(m: string): never {
      throw new Error(m);
    },
  };
  return (code: string, id = '/x/src/panels/a.ts') => (p.transform as unknown as Hook).call(ctx, code, id);
}

describe('katexAtBuildTime', () => {
  test('a literal becomes a tree: the katex span, its MathML and its HTML, with KaTeX’s classes', async () => {
    const run = await plugin();
    const out = run("const a = tex('\\\\sqrt{\\\\Delta}', true);")!.code;
    const m = /tex\((\[.*\]), true\)/.exec(out);
    expect(m).not.toBeNull();
    const tree = JSON.parse(m![1]);
    // [tag, ns, class, style, attrs, ...children]
    expect(tree[0]).toBe('span');
    expect(tree[2]).toBe('katex-display');
    const text = JSON.stringify(tree);
    expect(text).toContain('"math",2'); // MathML, in its namespace
    expect(text).toContain('"svg",1'); // the radical is an SVG path
    expect(text).toContain('katex-html');
    expect(text).toContain('Δ');
  });
  test('inline by default; prettier’s multi-line calls and escapes are read as written', async () => {
    const run = await plugin();
    const out = run("x(tex(\n  'A = d\\\\cdot d',\n))")!.code;
    expect(out).toMatch(/^x\(tex\(\["span",0,"katex"/);
    expect(out).toMatch(/, false\)\)$/);
    expect(out).toContain('⋅');
  });
  test('a call that is not a literal stops the build; other files and names are left alone', async () => {
    const run = await plugin();
    expect(() => run('tex(src)')).toThrow(/string literal/);
    expect(run('vertex(1); tex2(2)')).toBeNull();
    expect(run("tex('a')", '/x/src/panels/tex.ts')).toBeNull();
  });
});
