// The road scene's traffic as the simulation's spray (issue 11, spray from the traffic ahead): the
// nearest car ahead in our lane sets trafficDistance and trafficVehicleArea while the road is shown.
import { expect, it } from 'vitest';
import { RoadSceneSource } from '../../src/background';
import { kmh, meanBendCosine, sprayDeposition } from '../../src/sim';
import { WindshieldPlayer } from '../../src/widget/player';
import { nearestCarAhead } from '../../src/background/road/traffic';

it('the nearest car ahead sets the spray and it follows the car; a distance the user sets wins; another background: none', () => {
  const canvas = document.createElement('canvas');
  canvas.style.width = '160px';
  canvas.style.height = '90px';
  document.body.append(canvas);
  const player = new WindshieldPlayer({ params: { rainRate: 4, carSpeed: 100 }, paused: true });
  player.attach(canvas);
  const sim = player.sim;
  const road = (): RoadSceneSource => player['backdrop'].current!.current as RoadSceneSource;
  const car = new Float64Array(2);
  /** The spray the simulation's formula gives for this distance and area (spray.ts, through the bent glass). */
  const expected = (distance: number, area: number): number =>
    meanBendCosine(sim.glass) * sprayDeposition(distance, area, sim.params.roadFilmDepth * 1e-3, kmh(sim.params.carSpeed), sim.glass.tilt);
  try {
    player.advance(1, 0.5);
    expect(road()).toBeInstanceOf(RoadSceneSource);
    expect(nearestCarAhead(road().travel, car)).toBe(true);
    expect(car[0]).toBeGreaterThan(15); // the car 24 m ahead in our lane (road/layout.ts), less its length and drift
    expect(car[0]).toBeLessThan(30);
    expect(sim.traffic).toEqual([car[0], car[1]]);
    expect(sim.params.trafficDistance).toBe(0); // what the user set (the default): the panel and a shared link keep it
    expect(sim.mist.sprayVolumeRate).toBeGreaterThan(0);
    expect(Math.abs(sim.mist.sprayVolumeRate / expected(car[0], car[1]) - 1)).toBeLessThan(1e-12);
    const sprayed = sim.budget.sprayVolume;
    expect(sprayed).toBeGreaterThan(0);

    // 40 s on at 100 km/h the car has drifted along its lane (±2.5 m over 97 m of travel): the spray follows
    const before = car[0];
    player.advance(40, 5);
    expect(nearestCarAhead(road().travel, car)).toBe(true);
    expect(Math.abs(car[0] - before)).toBeGreaterThan(0.1);
    expect(sim.traffic).toEqual([car[0], car[1]]);
    expect(Math.abs(sim.mist.sprayVolumeRate / expected(car[0], car[1]) - 1)).toBeLessThan(1e-12);
    expect(sim.budget.sprayVolume).toBeGreaterThan(sprayed);

    // the user's vehicle wins over the scene's, and 0 hands it back
    expect(player.set('trafficDistance', 60).ok).toBe(true);
    player.advance(2, 1);
    expect(sim.traffic).toEqual([60, 2.5]);
    expect(Math.abs(sim.mist.sprayVolumeRate / expected(60, 2.5) - 1)).toBeLessThan(1e-12);
    player.set('trafficDistance', 0);
    player.advance(0.1, 0.1);
    expect(nearestCarAhead(road().travel, car)).toBe(true);
    expect(sim.traffic).toEqual([car[0], car[1]]);

    // another background: no traffic, the user's values back (distance 0, the default area), no spray
    const picture = document.createElement('canvas');
    picture.width = 64;
    picture.height = 36;
    picture.getContext('2d')!.fillRect(0, 0, 64, 36);
    player.setBackground({ kind: 'canvas', canvas: picture });
    player.advance(0.1, 0.1);
    expect(road()).not.toBeInstanceOf(RoadSceneSource);
    expect(sim.traffic[0]).toBe(0);
    expect(sim.params.trafficDistance).toBe(0);
    expect(sim.mist.sprayVolumeRate).toBe(0);
    const after = sim.budget.sprayVolume;
    player.advance(1, 1);
    expect(sim.budget.sprayVolume).toBe(after);
  } finally {
    player.dispose();
    canvas.remove();
  }
});
