// `cem analyze` (npm run build:lib): the Custom Elements Manifest of <windshield-rain>, read from
// the element's source, for IDEs, Storybook and documentation tools (package.json "customElements").
export default {
  globs: ['src/widget/element.ts'],
  outdir: '.',
  litelement: false,
  dependencies: false,
  packagejson: false,
};
