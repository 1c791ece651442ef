import js from '@eslint/js';
import tseslint from 'typescript-eslint';

// The layers (docs/architecture.md): each folder of src/ imports only the
// folders below it, and three.js is imported only by src/scene and by the
// bench's three.js peer in src/bench/peers:
//
//   math    ← nothing (no packages either)
//   eye     ← math (eye/bench.ts, the eye's benchmark: also state, bench, node's modules)
//   state   ← math, eye (the eye's keys: shadow modes, aims, image sizes)
//   scene   ← math, state, three
//   bench   ← math, node's modules (bench/peers: math and three)
//   panels  ← math, state, eye, bench (the speed and crack panels' worker), katex; never three
//   main.ts ← anything but three (it loads scene/ for the 3D view)
//
// A relative import is known by the top-level folder it reaches ("../state/x",
// "../../math"): folder names inside src/ do not repeat, so this holds at any
// depth. The same patterns hold static imports (no-restricted-imports) and
// dynamic import() (layers/dynamic-imports below).
const FOLDERS = ['math', 'eye', 'state', 'scene', 'panels', 'bench', 'deck'];
const reaching = (names) => `^(\\.\\./)+(${names.join('|')})(/|\\.ts$|$)`;
const THREE = { regex: '^three(/|$)', message: 'three.js is imported only by src/scene and src/bench/peers' };

/** The patterns for a folder that may import itself, `allowed`, packages when `packages`, three.js when `three`. */
function layer(self, allowed, { packages = false, three = false } = {}) {
  const forbidden = FOLDERS.filter((f) => f !== self && !allowed.includes(f));
  const names = allowed.length ? allowed.map((f) => 'src/' + f).join(', ') : 'nothing outside itself';
  const patterns = [{ regex: reaching(forbidden), message: `src/${self} imports ${names}` }];
  if (!packages)
    patterns.push({
      regex: three ? '^(?!three(/|$))[^.]' : '^[^.]',
      message: `src/${self} imports no packages${three ? ' but three.js' : ''}`,
    });
  else if (!three) patterns.push(THREE);
  return rules(patterns);
}

const rules = (patterns) => ({
  'no-restricted-imports': ['error', { patterns }],
  'layers/dynamic-imports': ['error', ...patterns],
});

// no-restricted-imports does not look at import(): this rule applies its patterns there.
const layers = {
  rules: {
    'dynamic-imports': {
      meta: { type: 'problem', schema: false },
      create(context) {
        const patterns = context.options.map((p) => ({ re: new RegExp(p.regex), message: p.message }));
        return {
          ImportExpression(node) {
            const src = node.source;
            if (src.type !== 'Literal' || typeof src.value !== 'string') return;
            for (const p of patterns) if (p.re.test(src.value)) context.report({ node, message: p.message });
          },
        };
      },
    },
  },
};

export default tseslint.config(
  {
    ignores: [
      'dist/',
      'dist-lib/',
      'dist-single/',
      'node_modules/',
      'test-results/',
      'bench-results/',
      'coverage/',
      'reports/',
      '.stryker-tmp/',
    ],
  },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    plugins: { layers },
    languageOptions: {
      globals: {
        console: 'readonly',
        process: 'readonly',
        window: 'readonly',
        document: 'readonly',
        performance: 'readonly',
        requestAnimationFrame: 'readonly',
        setTimeout: 'readonly',
        clearTimeout: 'readonly',
        URL: 'readonly',
      },
    },
    rules: {
      'one-var': 'off',
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_' }],
    },
  },
  { files: ['src/math/**/*.ts'], rules: layer('math', []) },
  { files: ['src/eye/**/*.ts'], ignores: ['src/eye/bench.ts'], rules: layer('eye', ['math']) },
  { files: ['src/eye/bench.ts'], rules: layer('eye', ['math', 'state', 'bench'], { packages: true }) },
  { files: ['src/state/**/*.ts'], rules: layer('state', ['math', 'eye']) },
  { files: ['src/scene/**/*.ts'], rules: layer('scene', ['math', 'state'], { three: true }) },
  // The bench times math's kernels against three.js; only its peers (src/bench/peers) touch three.js.
  {
    files: ['src/bench/**/*.ts'],
    ignores: ['src/bench/peers/**'],
    rules: layer('bench', ['math'], { packages: true }),
  },
  { files: ['src/bench/peers/**/*.ts'], rules: layer('bench', ['math'], { packages: true, three: true }) },
  { files: ['src/panels/**/*.ts'], rules: layer('panels', ['math', 'state', 'eye', 'bench'], { packages: true }) },
  { files: ['src/deck/**/*.ts'], rules: layer('deck', [], { packages: true }) },
  // main.ts sits in src/ itself: its imports start with ./ and it may reach every layer.
  {
    files: ['src/main.ts'],
    rules: rules([{ regex: '^\\./deck(/|$)', message: 'the page does not import the deck' }, THREE]),
  },
);
