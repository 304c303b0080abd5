// The batch files in docs/batch (issue 26, item 4) are valid for their tools: the Kubernetes Job
// against the Kubernetes API's schema (kubernetes-models' validate(): types and required fields),
// the Dockerfile by dockerfile-utils' validator (the one behind VS Code's Docker language server),
// the Slurm script by `bash -n` and its #SBATCH lines against sbatch's long options (no parser of
// Slurm scripts is on the registries). Each runs the render command with a --shard the tool fills in.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parse } from 'yaml';
import { validate } from 'dockerfile-utils';
import { Job } from 'kubernetes-models/batch/v1';
import { parseRenderArgs } from '../../scripts/render/args';

const root = resolve(import.meta.dirname, '../..');
const read = (name: string): string => readFileSync(resolve(root, 'docs/batch', name), 'utf8');

/** The render command's flags in a shell line (after scripts/render.ts), variables filled in. */
function renderFlags(line: string, variables: Record<string, string>): string[] {
  const filled = line.replace(/\$\{(\w+)\}|\$(\w+)/g, (_, a: string, b: string) => variables[a ?? b] ?? `$${a ?? b}`);
  const after = filled.slice(filled.indexOf('scripts/render.ts') + 'scripts/render.ts'.length);
  return after.replace(/\\\n/g, ' ').split(/\s+/).filter((t) => t !== '').map((t) => t.replace(/^"(.*)"$/, '$1'));
}

describe('docs/batch', () => {
  it('render-job.yaml is a valid Indexed Job whose shards cover its completions', () => {
    const manifest = parse(read('render-job.yaml')) as { spec: { completions: number; completionMode: string; template: { spec: { containers: { args: string[] }[] } } } };
    expect(() => new Job(manifest as never).validate()).not.toThrow();
    // a broken copy is caught: the validator is not a no-op
    const broken = structuredClone(manifest) as { spec: { completions: unknown } };
    broken.spec.completions = 'eight';
    expect(() => new Job(broken as never).validate()).toThrow(/completions must be integer/);
    expect(manifest.spec.completionMode).toBe('Indexed');
    const line = manifest.spec.template.spec.containers[0].args[0];
    for (let i = 0; i < manifest.spec.completions; i++) {
      const command = parseRenderArgs(renderFlags(line, { JOB_COMPLETION_INDEX: String(i) }));
      expect(command.shard).toEqual({ index: i, count: manifest.spec.completions });
    }
  });

  it('the Dockerfile has no problems dockerfile-utils finds', () => {
    const problems = validate(read('Dockerfile'));
    expect(problems.map((p) => p.message)).toEqual([]);
    expect(validate('FROM node:20\nCOPYY a b\n').length).toBeGreaterThan(0);
    expect(read('Dockerfile')).toMatch(/apt-get install[^\n]*chromium/);
  });

  it('render-array.slurm is a bash script of sbatch options whose tasks are the shards', () => {
    const script = read('render-array.slurm');
    execFileSync('bash', ['-n', resolve(root, 'docs/batch/render-array.slurm')]);
    // sbatch's long options (Slurm 23.11 `sbatch --help`), those a batch render would use
    const known = new Set(['account', 'array', 'batch', 'chdir', 'constraint', 'cpus-per-task', 'dependency', 'error', 'exclusive', 'gpus', 'gpus-per-node', 'gres', 'input', 'job-name', 'mail-type', 'mail-user', 'mem', 'mem-per-cpu', 'nodes', 'ntasks', 'ntasks-per-node', 'output', 'partition', 'qos', 'requeue', 'signal', 'time', 'tmp', 'wait']);
    const options = [...script.matchAll(/^#SBATCH --([\w-]+)(?:=(\S+))?/gm)].map((m) => [m[1], m[2]] as const);
    expect(options.length).toBeGreaterThan(3);
    for (const [name] of options) expect(known.has(name), `#SBATCH --${name}`).toBe(true);
    const array = options.find(([name]) => name === 'array')![1]!;
    const match = /^(\d+)-(\d+)(?:%\d+)?$/.exec(array);
    expect(match).not.toBeNull();
    const [first, last] = [Number(match![1]), Number(match![2])];
    expect(first).toBe(0);
    for (let i = first; i <= last; i++) {
      const command = parseRenderArgs(renderFlags(script, { SLURM_ARRAY_TASK_ID: String(i), SLURM_ARRAY_TASK_COUNT: String(last - first + 1), DATA: '/data' }));
      expect(command.shard).toEqual({ index: i, count: last - first + 1 });
    }
  });
});
