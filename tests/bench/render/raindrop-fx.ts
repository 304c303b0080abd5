// Benchmark page of the competitor, raindrop-fx 1.0.8 (SardineFish: WebGL2 rain on glass with a
// blurred background, mist and drops), timed by the same loop as ours (benchLoop.ts).
//   ?drops=N&seconds=S&sizes=matched|default
// "Equal drop count" for raindrop-fx: its simulator holds N raindrops (simulator.raindrops, the
// sliding drops it draws one sprite each, trail drops included), topped up every frame like ours
// through its own spawner. sizes=matched gives them our drops' on-screen diameters (ours: 1…5 mm,
// ≈ 1.6…8 px at 1280×720 in the product's framing, the same skew towards small drops) and no evaporation (ours do not
// evaporate either); sizes=default keeps its own look (60…100 px drops that evaporate). Its physics
// (gravity, random resistance, merging, trail drops) and its mist and tiny-droplet layers run with
// their defaults.
import RaindropFX from 'raindrop-fx';
import roadPictureUrl from './road.png?url';
import { benchLoop, publish, type BenchResult } from './benchLoop';

/**
 * Our drops' diameter on screen, px per mm, at the glass centre 0.5 m away: 1280×720 and the
 * product's framing of render.ts (fov=fit: 2·atan(0.45) ≈ 48.5° vertical).
 */
const PX_PER_MM = 720 / (2 * 500 * 0.45);

async function run(): Promise<BenchResult> {
  const query = new URLSearchParams(location.search);
  const target = Number(query.get('drops') ?? 0);
  const seconds = Number(query.get('seconds') ?? 4);
  const sizes = query.get('sizes') ?? 'matched';
  const matched = sizes === 'matched';
  const canvas = document.getElementById('view') as HTMLCanvasElement;
  const rect = canvas.getBoundingClientRect();
  canvas.width = Math.round(rect.width);
  canvas.height = Math.round(rect.height);

  const fx = new RaindropFX({
    canvas,
    background: roadPictureUrl,
    // the top-up below keeps the count; its own spawner (which spawns while it holds ≤ spawnLimit)
    // adds at most one drop, at t = 0
    spawnLimit: target - 1,
    spawnInterval: [1e9, 1e9],
    ...(matched ? { spawnSize: [1 * PX_PER_MM, 5 * PX_PER_MM] as [number, number], evaporate: 0 } : {}),
  });
  await fx.start();

  let seed = 12345;
  const random = (): number => ((seed = (seed * 16807) % 2147483647) / 2147483647);
  const [minSize, maxSize] = fx.options.spawnSize;
  const simulator = fx.simulator;
  const topUp = (): void => {
    // at most 2500 a frame: it grows its instance buffer (3000 to start) by doubling once per
    // frame, and throws when the drops outgrow it faster
    const upTo = Math.min(target, simulator.raindrops.length + 2500);
    for (let n = simulator.raindrops.length; n < upTo; n++) {
      const u = random();
      // matched: our skew (diameter 1 + 4·x² mm); default: its own uniform range
      const size = matched ? (1 + 4 * u * u) * PX_PER_MM : minSize + (maxSize - minSize) * u;
      // a position of its own vector type (zogra-renderer vec2), cloned from its viewport size
      const position = fx.options.viewport.size.clone();
      position.x = random() * canvas.width;
      position.y = random() * canvas.height;
      const drop = simulator.spawner.spawn(position, size);
      simulator.add(drop);
    }
  };

  const result = await benchLoop(seconds, () => {
    topUp();
    return simulator.raindrops.length;
  });
  let visible = 0;
  for (const drop of simulator.raindrops) {
    if (!drop.destroied && drop.pos.x >= 0 && drop.pos.x <= canvas.width && drop.pos.y >= 0 && drop.pos.y <= canvas.height) visible++;
  }
  fx.stop();
  return {
    impl: 'raindrop-fx',
    drops: target,
    dropsVisible: visible,
    ...result,
    width: canvas.width,
    height: canvas.height,
    background: 'image',
    sizes,
  };
}

publish(run());
