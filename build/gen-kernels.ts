// The float64 and float32 kernels from one source. Each template in
// build/kernels/ is the float64 code of its methods, plus two markers
// (build/kernels/markers.ts) for what differs on purpose; this generator
// writes, per template, the float64 module (the template with the markers
// folded away) and the float32 module (the same code with every float
// operation rounded by Math.fround, as a shader computes). Run it with
// `npm run gen:kernels` (npm install runs it too: the outputs are not
// committed, the templates are their source); tests/math/generated.test.ts
// fails when an output on disk is stale.
//
// What float32 rounds: every read of the input arrays (the kernel's first two
// parameters) and the result of every +, −, ×, ÷ and Math.sqrt. Exact
// operations are left alone (negation, Math.abs, comparisons, x + 0), and so is the
// integer arithmetic: for-loop headers, array indices, ++/--, compound
// assignments (`hits += hit`) and expressions marked integer with `| 0`. A numeric literal that float32 cannot hold is
// an error, so no constant is silently rounded.
//
// The markers: `F32` is true in the float32 output and false in the float64
// one; conditions and `F32 ? a : b` are folded, and the branch not taken is
// not emitted. `f64(x)` evaluates x in double in both (no rounding inside)
// and, in float32, rounds the result once (a shader's fallback to double).
//
// Two directives, comments before a loop: `// unroll N` (N rays per pass,
// see Emitter.unrolled) and `// split steps` (the loop written twice, as it
// is for a trace and without its `if (s !== undefined)` steps for the batch).
//
// Which functions are kernels: `export const name: SphereKernel = function
// name(rays, …) { … };` — exported, typed by the registry, first parameter
// `rays`. The float32 module holds only the kernels (named with a `32`
// suffix) and imports the template's other functions from the float64 one.
// The text is spliced (not reprinted), so comments and layout survive, then
// formatted with the repository's prettier settings.

import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { format, resolveConfig } from 'prettier';
import ts from 'typescript';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');

/** Each template and the two modules written from it. */
export const TEMPLATES = [
  { template: 'build/kernels/sphere.ts', f64: 'src/math/sphere.ts', f32: 'src/math/sphere32.ts' },
  { template: 'build/kernels/triangle.ts', f64: 'src/math/triangle.ts', f32: 'src/math/triangle32.ts' },
];

type Precision = 'float64' | 'float32';

const ROUNDED = new Set([
  ts.SyntaxKind.PlusToken,
  ts.SyntaxKind.MinusToken,
  ts.SyntaxKind.AsteriskToken,
  ts.SyntaxKind.SlashToken,
]);

const FLOAT32_HEADER = `// precision 'float32': what a GPU shader computes. Inputs are rounded to
// float32 and every operation is rounded with Math.fround, so each result is
// the IEEE float32 result: a float32 +, −, ×, ÷ or √ evaluated in double and
// rounded once more is correctly rounded (double has 53 ≥ 2·24 + 2 bits;
// Figueroa, "When is double rounding innocuous?", SIGNUM 1995). Same shapes
// as the float64 methods: packed arrays in, nearest t or +Infinity out, steps
// filled only when given. JavaScript has no float32 FMA either, and GPUs
// often fuse a·b + c; these do not, so a shader can be a rounding or two
// better than this and no worse.`;

class Emitter {
  readonly sf: ts.SourceFile;
  readonly text: string;
  readonly f32: boolean;
  /** The input arrays of the kernel being emitted (their reads are rounded). */
  inputs = new Set<string>();
  /** While emitting a copy of an unrolled loop body: identifiers replaced (locals renamed, loop variables offset). */
  subst = new Map<string, string>();
  /** While emitting the batch copy of a loop marked `// split steps`: `if (s !== undefined) …` statements are dropped. */
  dropSteps = false;

  constructor(path: string, text: string, precision: Precision) {
    this.text = text;
    this.sf = ts.createSourceFile(path, text, ts.ScriptTarget.Latest, true, ts.ScriptKind.TS);
    this.f32 = precision === 'float32';
  }

  fail(node: ts.Node, why: string): never {
    const { line, character } = this.sf.getLineAndCharacterOfPosition(node.getStart(this.sf));
    throw new Error(`${this.sf.fileName}:${line + 1}:${character + 1}: ${why}`);
  }

  /** The constant value of a condition built from F32 with !, && and ||; undefined when it depends on more. */
  constant(e: ts.Expression): boolean | undefined {
    if (ts.isIdentifier(e) && e.text === 'F32') return this.f32;
    if (ts.isParenthesizedExpression(e)) return this.constant(e.expression);
    if (ts.isPrefixUnaryExpression(e) && e.operator === ts.SyntaxKind.ExclamationToken) {
      const v = this.constant(e.operand);
      return v === undefined ? undefined : !v;
    }
    if (ts.isBinaryExpression(e)) {
      const op = e.operatorToken.kind;
      if (op === ts.SyntaxKind.AmpersandAmpersandToken || op === ts.SyntaxKind.BarBarToken) {
        const and = op === ts.SyntaxKind.AmpersandAmpersandToken;
        const l = this.constant(e.left),
          r = this.constant(e.right);
        if (l === !and || r === !and) return !and;
        if (l === and && r === and) return and;
      }
    }
    return undefined;
  }

  /** A condition with its F32 parts folded (the result is not constant). */
  condition(e: ts.Expression, round: boolean): string {
    if (ts.isParenthesizedExpression(e)) return `(${this.condition(e.expression, round)})`;
    if (ts.isBinaryExpression(e)) {
      const op = e.operatorToken.kind;
      if (op === ts.SyntaxKind.AmpersandAmpersandToken || op === ts.SyntaxKind.BarBarToken) {
        const and = op === ts.SyntaxKind.AmpersandAmpersandToken;
        const l = this.constant(e.left),
          r = this.constant(e.right);
        if (l === and) return this.condition(e.right, round);
        if (r === and) return this.condition(e.left, round);
        return `${this.condition(e.left, round)} ${and ? '&&' : '||'} ${this.condition(e.right, round)}`;
      }
    }
    return this.gen(e, round);
  }

  /** Statements of a branch, without the braces of a block. */
  branch(s: ts.Statement, round: boolean): string {
    if (ts.isBlock(s)) return s.statements.map((x) => this.withTrivia(x, round)).join('');
    return this.withTrivia(s, round);
  }

  /** A node with its leading comments and white space. */
  withTrivia(n: ts.Node, round: boolean): string {
    const g = this.gen(n, round);
    // A statement folded away takes its comments with it.
    return g === '' ? '' : this.text.slice(n.pos, n.getStart(this.sf)) + g;
  }

  /** The node's text from its start, children spliced in as generated. */
  splice(node: ts.Node, round: boolean, childRound?: (c: ts.Node) => boolean): string {
    const kids = node.getChildren(this.sf).filter((k) => !ts.isJSDoc(k));
    if (kids.length === 0) return this.text.slice(node.getStart(this.sf), node.end);
    let out = '';
    let p = node.getStart(this.sf);
    for (const k of kids) {
      const ks = k.getStart(this.sf);
      const g = this.gen(k, childRound ? childRound(k) : round);
      // A statement folded away takes its comments with it.
      if (g !== '' && ks > p) out += this.text.slice(p, ks);
      out += g;
      p = Math.max(p, k.end);
    }
    return out + this.text.slice(p, node.end);
  }

  /**
   * A loop marked `// unroll U`: its header `for (let v = …, …; v < n; v++, w += c, …)`
   * becomes U iterations per pass — the body's statements emitted U times,
   * interleaved statement by statement (copy c with its locals renamed and
   * each loop variable w read as w + c·step) — then the original loop for
   * the rest. A statement of the body must not depend on another copy's
   * (shared scratch is used within one statement), and `continue` is not
   * allowed in it.
   */
  unrolled(node: ts.ForStatement, U: number, round: boolean): string {
    const init = node.initializer;
    if (!init || !ts.isVariableDeclarationList(init)) this.fail(node, 'unroll: the loop declares its variables');
    const cond = node.condition;
    if (!cond || !ts.isBinaryExpression(cond) || cond.operatorToken.kind !== ts.SyntaxKind.LessThanToken)
      this.fail(node, 'unroll: the condition is v < n');
    const counter = cond.left.getText(this.sf);
    const bound = cond.right.getText(this.sf);
    const steps = new Map<string, number>();
    const incs = node.incrementor ? flatten(node.incrementor) : [];
    for (const e of incs) {
      if (ts.isPostfixUnaryExpression(e) && e.operator === ts.SyntaxKind.PlusPlusToken)
        steps.set(e.operand.getText(this.sf), 1);
      else if (ts.isBinaryExpression(e) && e.operatorToken.kind === ts.SyntaxKind.PlusEqualsToken)
        steps.set(e.left.getText(this.sf), Number(e.right.getText(this.sf)));
      else this.fail(e, 'unroll: increments are v++ or v += constant');
    }
    const body = node.statement;
    if (!ts.isBlock(body)) this.fail(node, 'unroll: the body is a block');
    const locals = new Set<string>();
    const visit = (n: ts.Node) => {
      if (ts.isVariableDeclaration(n) && ts.isIdentifier(n.name)) locals.add(n.name.text);
      if (ts.isContinueStatement(n) || ts.isBreakStatement(n)) this.fail(n, 'unroll: no continue or break in the body');
      ts.forEachChild(n, visit);
    };
    visit(body);
    const copies: string[][] = [];
    for (let c = 0; c < U; c++) {
      this.subst = new Map();
      if (c > 0) {
        for (const l of locals) this.subst.set(l, `${l}_${c}`);
        for (const [v, st] of steps) this.subst.set(v, `(${v} + ${c * st})`);
      }
      copies.push(body.statements.map((x) => (c === 0 ? this.withTrivia(x, round) : '\n' + this.gen(x, round))));
      this.subst = new Map();
    }
    const interleaved = body.statements.map((_, q) => copies.map((cp) => cp[q]).join('')).join('');
    const decls = init.getText(this.sf);
    const head = `for (; ${counter} + ${U - 1} < ${bound}; ${[...steps].map(([v, st]) => `${v} += ${U * st}`).join(', ')})`;
    const tail = `for (; ${counter} < ${bound}; ${incs.map((e) => e.getText(this.sf)).join(', ')})`;
    return `{\n${decls};\n// ${U} at a time (unrolled by build/gen-kernels.ts), then the rest\n${head} {${interleaved}\n}\n${tail}${this.withTrivia(body, round)}\n}`;
  }

  gen(node: ts.Node, round: boolean): string {
    const f32 = this.f32;
    if (ts.isIdentifier(node) && node.text === 'F32') return String(f32);
    if (ts.isIdentifier(node) && this.subst.has(node.text)) {
      const named = ts.isPropertyAccessExpression(node.parent) && node.parent.name === node;
      if (!named) return this.subst.get(node.text)!;
    }
    if (ts.isNumericLiteral(node) && f32 && round) {
      const v = Number(node.text);
      if (Math.fround(v) !== v) this.fail(node, `the literal ${node.text} is not a float32 (mark it F32 ? … : …)`);
    }
    if (ts.isIfStatement(node)) {
      if (this.dropSteps && !node.elseStatement && node.expression.getText(this.sf) === 's !== undefined') return '';
      const c = this.constant(node.expression);
      // Folded as the else of another if: keep it one statement.
      const wrap = (x: string) => (ts.isIfStatement(node.parent) && node.parent.elseStatement === node ? `{${x}}` : x);
      if (c === true) return wrap(this.branch(node.thenStatement, round));
      if (c === false) return node.elseStatement ? wrap(this.branch(node.elseStatement, round)) : wrap('');
      if (!/\bF32\b/.test(node.expression.getText(this.sf))) return this.splice(node, round);
      const cond = this.condition(node.expression, round);
      const then = this.withTrivia(node.thenStatement, round);
      const els = node.elseStatement;
      const rest = els ? this.text.slice(node.thenStatement.end, els.pos) + this.withTrivia(els, round) : '';
      return `if (${cond})${then}${rest}`;
    }
    if (ts.isConditionalExpression(node)) {
      const c = this.constant(node.condition);
      if (c !== undefined) return `(${this.gen(c ? node.whenTrue : node.whenFalse, round)})`;
    }
    if (ts.isForStatement(node)) {
      const trivia = this.text.slice(node.pos, node.getStart(this.sf));
      // `// unroll N`, or `// unroll N float64` for the float64 kernel only.
      const unroll = /\/\/ unroll (\d+)( float64)?/.exec(trivia);
      const plain = () => this.splice(node, round, (k) => (k === node.statement ? round : false));
      const batch = () => (unroll && !(unroll[2] && f32) ? this.unrolled(node, Number(unroll[1]), round) : plain());
      // `// split steps`: the loop twice, as written for a trace (steps given)
      // and, for the batch, without its `if (s !== undefined) …` statements.
      // A step written in the loop keeps every value it shows alive to the
      // end of the pass, on the stack for V8's deoptimizer, even when no
      // steps are given (measured: textbook 12% faster without).
      if (/\/\/ split steps/.test(trivia)) {
        const traced = plain();
        this.dropSteps = true;
        const fast = batch();
        this.dropSteps = false;
        const head =
          '// With steps (a trace), as written; without, the same loop without the steps (split by build/gen-kernels.ts).';
        return `if (s !== undefined) {\n${head}\n${traced}\n} else ${fast.startsWith('{') ? fast : `{\n${fast}\n}`}`;
      }
      return batch();
    }
    if (ts.isElementAccessExpression(node)) {
      const s = this.splice(node, round, (k) => (k === node.argumentExpression ? false : round));
      const input = ts.isIdentifier(node.expression) && this.inputs.has(node.expression.text);
      return f32 && round && input ? `fr(${s})` : s;
    }
    if (ts.isPrefixUnaryExpression(node) || ts.isPostfixUnaryExpression(node)) {
      const op = node.operator;
      if (op === ts.SyntaxKind.PlusPlusToken || op === ts.SyntaxKind.MinusMinusToken) return this.splice(node, false);
    }
    if (ts.isBinaryExpression(node)) {
      const op = node.operatorToken.kind;
      if (op >= ts.SyntaxKind.FirstCompoundAssignment && op <= ts.SyntaxKind.LastCompoundAssignment)
        return this.splice(node, false);
      // `x | 0`: integer arithmetic, declared so.
      if (op === ts.SyntaxKind.BarToken && node.right.getText(this.sf) === '0') return this.splice(node, false);
      // x + 0 (which turns −0 into +0) is exact: nothing to round.
      const plusZero = op === ts.SyntaxKind.PlusToken && node.right.getText(this.sf) === '0';
      if (f32 && round && ROUNDED.has(op) && !plusZero) return `fr(${this.splice(node, round)})`;
    }
    if (ts.isCallExpression(node)) {
      const callee = node.expression.getText(this.sf);
      if (callee === 'f64') {
        if (node.arguments.length !== 1) this.fail(node, 'f64 takes one expression');
        const inner = this.gen(node.arguments[0], false);
        return f32 ? `fr(${inner})` : `(${inner})`;
      }
      if (callee === 'Math.sqrt' && f32 && round) return `fr(${this.splice(node, round)})`;
    }
    const fn = kernelOf(node);
    if (fn) {
      const name = kernelName(node)!;
      this.inputs = new Set(fn.parameters.slice(0, 2).map((p) => p.name.getText(this.sf)));
      const body = fn.body!;
      let s = this.text.slice(node.getStart(this.sf), body.getStart(this.sf));
      if (f32) s = s.replace(new RegExp(`\\b${name}\\b`, 'g'), `${name}32`);
      s += '{';
      if (f32) s += '\n  const fr = Math.fround; // read once, outside the loop';
      s += body.statements.map((x) => this.withTrivia(x, true)).join('');
      const last = body.statements[body.statements.length - 1];
      s += this.text.slice(last ? last.end : body.getStart(this.sf) + 1, node.end);
      this.inputs = new Set();
      return s;
    }
    return this.splice(node, round);
  }
}

/** The expressions of a comma list. */
function flatten(e: ts.Expression): ts.Expression[] {
  return ts.isBinaryExpression(e) && e.operatorToken.kind === ts.SyntaxKind.CommaToken
    ? [...flatten(e.left), ...flatten(e.right)]
    : [e];
}

/** A kernel: `export const name: SphereKernel = function name(rays, …) { … };` (its first parameter is `rays`). */
function kernelOf(node: ts.Node): ts.FunctionExpression | undefined {
  if (!ts.isVariableStatement(node) || !node.modifiers?.some((m) => m.kind === ts.SyntaxKind.ExportKeyword)) return;
  const [decl, ...more] = node.declarationList.declarations;
  const init = decl.initializer;
  if (more.length || !init || !ts.isFunctionExpression(init)) return;
  return init.parameters[0]?.name.getText() === 'rays' ? init : undefined;
}

function kernelName(node: ts.Node): string | undefined {
  return kernelOf(node) ? (node as ts.VariableStatement).declarationList.declarations[0].name.getText() : undefined;
}

/** `let` declarations never assigned after their initialiser become `const` (prefer-const). */
function constify(text: string): string {
  const sf = ts.createSourceFile('x.ts', text, ts.ScriptTarget.Latest, true, ts.ScriptKind.TS);
  const assigned = new Set<string>();
  const lists: ts.VariableDeclarationList[] = [];
  const visit = (n: ts.Node) => {
    if (ts.isBinaryExpression(n) && n.operatorToken.kind >= ts.SyntaxKind.FirstAssignment) {
      if (n.operatorToken.kind <= ts.SyntaxKind.LastAssignment) collectTargets(n.left, assigned);
    }
    if ((ts.isPrefixUnaryExpression(n) || ts.isPostfixUnaryExpression(n)) && ts.isIdentifier(n.operand))
      if (n.operator === ts.SyntaxKind.PlusPlusToken || n.operator === ts.SyntaxKind.MinusMinusToken)
        assigned.add(n.operand.text);
    if (ts.isVariableDeclarationList(n) && n.flags & ts.NodeFlags.Let && !ts.isForStatement(n.parent)) lists.push(n);
    ts.forEachChild(n, visit);
  };
  visit(sf);
  const edits = lists
    .filter((l) => l.declarations.every((d) => d.initializer && ts.isIdentifier(d.name) && !assigned.has(d.name.text)))
    .map((l) => l.getStart(sf));
  let out = text;
  for (const p of edits.sort((a, b) => b - a)) out = out.slice(0, p) + 'const' + out.slice(p + 3);
  return out;
}

function collectTargets(e: ts.Expression, into: Set<string>): void {
  if (ts.isIdentifier(e)) into.add(e.text);
  else if (ts.isParenthesizedExpression(e)) collectTargets(e.expression, into);
  else if (ts.isBinaryExpression(e) && e.operatorToken.kind === ts.SyntaxKind.EqualsToken) {
    collectTargets(e.left, into);
    collectTargets(e.right, into);
  }
}

/** Drops import specifiers the module does not use, imports left empty, and unused module-level constants. */
function pruneImports(text: string): string {
  const consts = ts.createSourceFile('x.ts', text, ts.ScriptTarget.Latest, true, ts.ScriptKind.TS);
  for (const st of [...consts.statements].reverse()) {
    if (!ts.isVariableStatement(st) || st.modifiers?.some((m) => m.kind === ts.SyntaxKind.ExportKeyword)) continue;
    const names = st.declarationList.declarations.map((d) => d.name.getText(consts));
    const rest = text.slice(0, st.pos) + text.slice(st.end);
    if (names.every((nm) => !new RegExp(`\\b${nm}\\b`).test(rest))) text = text.slice(0, st.pos) + text.slice(st.end);
  }
  const sf = ts.createSourceFile('x.ts', text, ts.ScriptTarget.Latest, true, ts.ScriptKind.TS);
  const imports = sf.statements.filter(ts.isImportDeclaration);
  const body = text.slice(imports.length ? imports[imports.length - 1].end : 0);
  let out = text;
  for (const imp of [...imports].reverse()) {
    const named = imp.importClause?.namedBindings;
    if (!named || !ts.isNamedImports(named)) continue;
    const used = named.elements.filter((el) => new RegExp(`\\b${el.name.text}\\b`).test(body));
    const from = imp.moduleSpecifier.getText(sf);
    const typeOnly = imp.importClause!.isTypeOnly ? 'type ' : '';
    const repl = used.length
      ? `import ${typeOnly}{ ${used.map((el) => el.getText(sf)).join(', ')} } from ${from};`
      : '';
    const end = repl === '' && out[imp.end] === '\n' ? imp.end + 1 : imp.end;
    out = out.slice(0, imp.getStart(sf)) + repl + out.slice(end);
  }
  return out;
}

/** One output module (unformatted) of a template. */
function emit(templatePath: string, f64Path: string, precision: Precision): string {
  const text = readFileSync(join(ROOT, templatePath), 'utf8');
  const em = new Emitter(templatePath, text, precision);
  const f32 = precision === 'float32';
  const header = `// GENERATED from ${templatePath} by build/gen-kernels.ts (npm install runs it;
// npm run gen:kernels after a template changes). Not committed (.gitignore): do
// not edit; change the template. tests/math/generated.test.ts fails when this
// file is stale.
`;
  const stmts = em.sf.statements;
  const first = stmts[0];
  let out = f32 ? header + '//\n' + FLOAT32_HEADER + '\n' : header + '//\n' + text.slice(0, first.getStart(em.sf));
  if (!f32) out = out.replace(/\n+$/, '\n\n');
  else out += '\n';
  const helpers: string[] = [];
  for (const st of stmts) {
    if (ts.isImportDeclaration(st)) {
      const from = (st.moduleSpecifier as ts.StringLiteral).text;
      if (from === './markers') continue;
      if (!from.startsWith('../../src/math/')) em.fail(st, `templates import from src/math only, not ${from}`);
      const local = './' + from.slice('../../src/math/'.length);
      out += st.getText(em.sf).replace(/(['"]).*\1;?$/, `'${local}';`) + '\n';
      continue;
    }
    if (f32 && ts.isFunctionDeclaration(st)) {
      if (st.name) helpers.push(st.name.text);
      continue;
    }
    if (f32) {
      const name = kernelName(st)!;
      out += `\n/** ${name} in float32: its arithmetic (${f64Path.replace('src/math/', '')}) with every input and operation rounded to float32. */\n`;
      out += em.gen(st, true) + '\n';
      continue;
    }
    out += em.withTrivia(st, true);
  }
  if (f32 && helpers.length)
    out = out.replace(
      /\n(import )/,
      `\nimport { ${helpers.join(', ')} } from './${f64Path.replace('src/math/', '').replace(/\.ts$/, '')}';\n$1`,
    );
  // The unroll and split directives are spent: drop them.
  out = out.replace(/\n[ \t]*\/\/ (unroll \d+( float64)?|split steps)[ \t]*(?=\n)/g, '');
  // An unrolled copy reads rays[(i + 6) + 3]: fold the constants (rays[i + 9]).
  out = out.replace(/\[\((\w+) \+ (\d+)\) \+ (\d+)\]/g, (_, v, a, b) => `[${v} + ${Number(a) + Number(b)}]`);
  return pruneImports(constify(out));
}

/** Every output path with its content, formatted as committed. */
export async function generate(): Promise<Record<string, string>> {
  const files: Record<string, string> = {};
  for (const t of TEMPLATES)
    for (const [precision, path] of [
      ['float64', t.f64],
      ['float32', t.f32],
    ] as const) {
      const config = (await resolveConfig(join(ROOT, path))) ?? {};
      files[path] = await format(emit(t.template, t.f64, precision), { ...config, filepath: join(ROOT, path) });
    }
  return files;
}

if (process.argv[1] && relative(process.argv[1], fileURLToPath(import.meta.url)) === '') {
  const files = await generate();
  for (const [path, content] of Object.entries(files)) writeFileSync(join(ROOT, path), content);
  console.log(`wrote ${Object.keys(files).join(', ')}`);
}
