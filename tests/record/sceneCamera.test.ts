// A scene file or a stored preset whose background is the camera asks first, as a link does: the
// camera starts only on the visitor's yes, and the background in force stays until then.
import { describe, expect, it } from 'vitest';
import { applySceneState } from '../../src/record/demoPanel';
import { readSceneFile, sceneFileText } from '../../src/record/sceneFile';
import { addUserPresets } from '../../src/record/userPresets';
import { defaultWindshieldSettings } from '../../src/render/settings';
import { baseSceneParams } from '../../src/widget/presets';
import type { WindshieldController } from '../../src/widget/controller';
import { FakeStorage, fakeDocument, fakeGui } from './fakes';

/** The controller calls applySceneState makes, recorded. */
function fakeController(): { controller: WindshieldController; backgrounds: unknown[]; params: unknown[] } {
  const backgrounds: unknown[] = [];
  const params: unknown[] = [];
  const controller = {
    split: false,
    setParams: (p: unknown) => {
      params.push(p);
      return { ok: true };
    },
    set: () => ({ ok: true }),
    setSplit: () => {},
    setBackground: (spec: unknown) => backgrounds.push(spec),
  } as unknown as WindshieldController;
  return { controller, backgrounds, params };
}

const webcamScene = (background = 'webcam'): string => sceneFileText({ ...baseSceneParams(), rainRate: 14 }, defaultWindshieldSettings(), false, background);

function read(text: string) {
  const state = readSceneFile(text, () => {});
  expect(state).not.toBeNull();
  return state!;
}

describe('a scene naming the camera', () => {
  it('asks first; the camera starts only on yes, once', () => {
    const { controller, backgrounds, params } = fakeController();
    const questions: string[] = [];
    let accept: (() => void) | null = null;
    applySceneState(controller, read(webcamScene()), {
      askCamera: (question, yes) => {
        questions.push(question);
        accept = yes;
      },
    });
    // the rest of the scene is applied at once; the background waits
    expect(params).toHaveLength(1);
    expect(backgrounds).toEqual([]);
    expect(questions).toHaveLength(1);
    expect(questions[0]).toMatch(/camera/);
    accept!();
    accept!();
    expect(backgrounds).toEqual([{ kind: 'webcam' }]);
  });

  it('without a way to ask, the camera stays off and a message says how to turn it on', () => {
    const { controller, backgrounds } = fakeController();
    const messages: string[] = [];
    applySceneState(controller, read(webcamScene(' WebCam ')), { onMessage: (m) => messages.push(m) });
    applySceneState(controller, read(webcamScene()));
    expect(backgrounds).toEqual([]);
    expect(messages).toEqual([expect.stringMatching(/camera.*"webcam" under background/)]);
  });

  it('does not ask again while the camera shows; other backgrounds apply at once', () => {
    const { controller, backgrounds } = fakeController();
    let asked = 0;
    applySceneState(controller, read(webcamScene()), { askCamera: () => asked++, background: 'webcam' });
    expect(asked).toBe(0);
    applySceneState(controller, read(webcamScene('night')), { askCamera: () => asked++ });
    expect(asked).toBe(0);
    expect(backgrounds).toEqual(['night']);
  });

  it('a stored preset naming the camera asks too when it is loaded', () => {
    const document = fakeDocument();
    try {
      const storage = new FakeStorage();
      storage.setItem('windshield-rain.presets', JSON.stringify({ 'with camera': webcamScene() }));
      const { controller, backgrounds } = fakeController();
      let asked = 0;
      const presets = addUserPresets(fakeGui(), {
        storage,
        current: () => webcamScene(),
        apply: (state) => applySceneState(controller, state, { askCamera: () => asked++ }),
        onMessage: () => {},
      });
      expect(presets.load('with camera')).toBe(true);
      expect(asked).toBe(1);
      expect(backgrounds).toEqual([]);
    } finally {
      document.restore();
    }
  });
});
