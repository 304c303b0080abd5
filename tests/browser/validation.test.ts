// The validation page in Chromium: its three uPlot charts render with their series, the controls
// recompute them, and a screenshot (test-results/screenshots/validation.png) shows the look.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { page } from 'vitest/browser';
import { mountValidationPage, type ValidationPage } from '../../src/validation/main';

let container: HTMLDivElement;
let view: ValidationPage;

beforeAll(async () => {
  await page.viewport(1200, 900);
  container = document.createElement('div');
  document.body.append(container);
  view = mountValidationPage(container);
  await view.ready;
});

afterAll(() => {
  view.destroy();
  container.remove();
});

const legendText = (chart: Element): string => chart.querySelector('.u-legend')?.textContent ?? '';

describe('the validation page', () => {
  it('renders three uPlot charts with non-empty canvases', () => {
    const charts = container.querySelectorAll('.uplot');
    expect(charts).toHaveLength(3);
    for (const chart of charts) {
      const canvas = chart.querySelector('canvas');
      expect(canvas).not.toBeNull();
      expect(canvas!.width).toBeGreaterThan(300);
      expect(canvas!.height).toBeGreaterThan(200);
      const rect = canvas!.getBoundingClientRect();
      expect(rect.width).toBeGreaterThan(300);
      expect(rect.height).toBeGreaterThan(200);
      // something was drawn: the canvas is not one flat colour
      const ctx = canvas!.getContext('2d')!;
      const pixels = ctx.getImageData(0, 0, canvas!.width, canvas!.height).data;
      let lit = 0;
      for (let i = 3; i < pixels.length; i += 4 * 16) if (pixels[i] > 0) lit++;
      expect(lit).toBeGreaterThan(100);
    }
  });

  it('the legends name every series', () => {
    const [accel, crit, sizes] = [...container.querySelectorAll('.uplot')];
    for (const v of ['10 µL', '20 µL', '30 µL', '40 µL']) expect(legendText(accel)).toContain(v);
    for (const name of ['untreated glass', 'silicone', 'FAS', 'ODS (experiment)', 'superhydrophobic']) {
      expect(legendText(crit)).toContain(`${name} — hemisphere`);
      expect(legendText(crit)).toContain(`${name} — cap`);
    }
    for (const name of ['sampled sizes in the air', 'Marshall–Palmer N(D)', 'sampled impacts on the glass', 'N(D)·v_n(D)']) {
      expect(legendText(sizes)).toContain(name);
    }
    expect(view.charts.acceleration.series).toHaveLength(5);
    expect(view.charts.criticalAngle.series).toHaveLength(11);
    expect(view.charts.sizes.series).toHaveLength(5);
  });

  it('shows the simulated zone boundaries and the χ² results as text, and links back to the demo', () => {
    const rows = container.querySelectorAll('table.boundaries tbody tr');
    expect(rows).toHaveLength(5); // four sizes and the experiment
    expect(rows[1].textContent).toMatch(/20 µL\d+\.\d\d m\/s\d+\.\d\d m\/s/);
    const stats = [...container.querySelectorAll('.stat')].map((p) => p.textContent ?? '');
    expect(stats.filter((s) => s.includes('χ² =') && s.includes('consistent with the analytic law'))).toHaveLength(2);
    const back = container.querySelector<HTMLAnchorElement>('a.back');
    expect(back?.getAttribute('href')).toBe('../../index.html');
  });

  it('the controls recompute the charts', async () => {
    const before = view.charts.acceleration.data[1].slice();
    await view.update({ glass: 'superhydrophobic' });
    const after = view.charts.acceleration.data[1];
    expect(after).not.toEqual(before);
    expect(container.querySelector('table.boundaries')?.textContent).toContain('m/s');

    const statBefore = container.querySelector('.card:last-of-type .stat')?.textContent;
    const rain = [...container.querySelectorAll<HTMLLabelElement>('label.control')].find((l) => l.textContent?.includes('rain rate'))!;
    const slider = rain.querySelector('input')!;
    slider.value = '50';
    slider.dispatchEvent(new Event('input', { bubbles: true }));
    await expect.poll(() => container.querySelector('.card:last-of-type .stat')?.textContent).not.toBe(statBefore);
    expect(view.settings.rainRate).toBe(50);
    expect(rain.querySelector('output')?.textContent).toBe('50 mm/h');

    // update() from code moves the controls too
    await view.update({ glass: 'ods', rainRate: 10 });
    expect(slider.value).toBe('10');
    expect(rain.querySelector('output')?.textContent).toBe('10 mm/h');
    expect(container.querySelector('select')?.value).toBe('ods');
  });

  it('looks right (test-results/screenshots/validation-*.png)', async () => {
    // The tester iframe is scaled down to fit the browser window: at 1100 × 680 it is not, so
    // the header and each card (its top part) and figure come out at full resolution.
    await page.viewport(1100, 680);
    await new Promise((r) => setTimeout(r, 100));
    const header = container.querySelector<HTMLElement>('header')!;
    header.scrollIntoView();
    await page.screenshot({ element: header, path: '../../test-results/screenshots/validation-header.png' });
    const cards = [...container.querySelectorAll<HTMLElement>('.card')];
    for (let k = 0; k < cards.length; k++) {
      // a card can be taller than the frame: its text and controls, then its figure
      const intro = cards[k].querySelector<HTMLElement>('h2')!;
      intro.scrollIntoView();
      await page.screenshot({ element: cards[k], path: `../../test-results/screenshots/validation-card${k + 1}.png` });
      const figure = cards[k].querySelector<HTMLElement>('figure')!;
      figure.scrollIntoView();
      await page.screenshot({ element: figure, path: `../../test-results/screenshots/validation-chart${k + 1}.png` });
    }
    // the whole page, scaled
    await page.viewport(1100, Math.ceil(container.scrollHeight) + 20);
    await new Promise((r) => setTimeout(r, 100));
    await page.screenshot({ element: container, path: '../../test-results/screenshots/validation.png' });
  });
});
