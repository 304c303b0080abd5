// renderOffline reads its options once, up front: a getter or Proxy trap that throws rejects the
// render with a message naming the option (issue 27, item 11), not with the getter's own error
// from somewhere inside the render; a scene's bad entries are left out by resolveScene instead.
import { describe, expect, it } from 'vitest';
import { renderOffline, type OfflineRenderOptions } from '../../src/record/offline';

const boom = (): never => {
  throw new Error('boom');
};

describe('renderOffline, hostile options', () => {
  it('a throwing getter is named in the rejection', async () => {
    const options = {
      input: new ArrayBuffer(8),
      get warmup(): number {
        return boom();
      },
    } as unknown as OfflineRenderOptions;
    await expect(renderOffline(options)).rejects.toThrow('renderOffline options.warmup could not be read (boom)');
  });

  it('a Proxy whose traps throw is named at its first option', async () => {
    const options = new Proxy({}, { get: boom }) as OfflineRenderOptions;
    await expect(renderOffline(options)).rejects.toThrow('renderOffline options.input could not be read (boom)');
  });

  it('no options at all is a TypeError that says what is needed', async () => {
    await expect(renderOffline(null as unknown as OfflineRenderOptions)).rejects.toThrow(/needs an options object with an input, not null/);
    await expect(renderOffline('clip.webm' as unknown as OfflineRenderOptions)).rejects.toThrow(/not string/);
  });

  it('well-formed options get past the reading (here, to the WebCodecs check Node fails)', async () => {
    await expect(renderOffline({ input: new ArrayBuffer(8) })).rejects.toThrow(/needs WebCodecs/);
  });
});
