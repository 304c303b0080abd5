/** Prints the parameter table of docs/parameters.md from PARAM_SPECS (`npx tsx tests/readme/param-table.ts`). */
import { PARAM_NAMES, PARAM_SPECS } from '../../src/sim/params';

export function paramTableRows(): string[] {
  return PARAM_NAMES.map((name) => {
    const s = PARAM_SPECS[name];
    const def = s.kind === 'choice' ? `\`${s.default}\`` : formatNumber(s.default);
    const range = s.kind === 'choice' ? s.options.map((o) => `\`${o}\``).join(' / ') : `${formatNumber(s.min)} … ${formatNumber(s.max)}`;
    return `| \`${name}\` | ${s.group} | ${s.unit || '–'} | ${def} | ${range} | ${s.description.replaceAll('|', '\\|')} |`;
  });
}

function formatNumber(x: number): string {
  if (Number.isInteger(x)) return String(x);
  if (Math.abs(x - 1 / 240) < 1e-12) return '1/240';
  if (Math.abs(x - Math.PI / 4) < 1e-12) return 'π/4';
  return String(+x.toPrecision(4));
}

if (process.argv[1]?.endsWith('param-table.ts')) {
  console.log('| parameter | group | unit | default | range | meaning |');
  console.log('|---|---|---|---|---|---|');
  for (const row of paramTableRows()) console.log(row);
}
