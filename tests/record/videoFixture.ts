// A test video with real structure, made in the test: a road-like gradient, a checkerboard that
// scrolls, a disc and a bar that move; encoded with WebCodecs through mediabunny.
import { BufferTarget, CanvasSource, Output, WebMOutputFormat } from 'mediabunny';

export function drawFixtureFrame(ctx: OffscreenCanvasRenderingContext2D | CanvasRenderingContext2D, width: number, height: number, t: number): void {
  const sky = ctx.createLinearGradient(0, 0, 0, height);
  sky.addColorStop(0, '#8fb0d8');
  sky.addColorStop(0.5, '#d8d8d0');
  sky.addColorStop(0.51, '#505048');
  sky.addColorStop(1, '#282824');
  ctx.fillStyle = sky;
  ctx.fillRect(0, 0, width, height);
  // a scrolling checkerboard on the lower half
  const cell = Math.max(4, Math.round(width / 24));
  const shift = Math.round(t * 60) % (2 * cell);
  for (let y = Math.round(height / 2); y < height; y += cell) {
    for (let x = -2 * cell; x < width; x += cell) {
      if ((Math.floor((x + 2 * cell) / cell) + Math.floor(y / cell)) % 2 === 0) {
        ctx.fillStyle = '#9a9a90';
        ctx.fillRect(x + shift, y, cell, cell);
      }
    }
  }
  ctx.fillStyle = '#f0c020';
  ctx.beginPath();
  ctx.arc(width * (0.2 + 0.6 * ((t * 0.5) % 1)), height * 0.3, height * 0.12, 0, 2 * Math.PI);
  ctx.fill();
  ctx.fillStyle = '#c01818';
  ctx.fillRect(width * 0.1, height * (0.55 + 0.3 * ((t * 0.7) % 1)), width * 0.8, Math.max(2, height * 0.04));
}

/** `frames` frames at `fps` of the fixture, as WebM (VP9) bytes. */
export async function makeFixtureVideo(width: number, height: number, frames: number, fps: number): Promise<Blob> {
  const canvas = new OffscreenCanvas(width, height);
  const ctx = canvas.getContext('2d')!;
  const target = new BufferTarget();
  const output = new Output({ format: new WebMOutputFormat(), target });
  const source = new CanvasSource(canvas, { codec: 'vp9', bitrate: 4e6 });
  output.addVideoTrack(source, { frameRate: fps });
  await output.start();
  for (let i = 0; i < frames; i++) {
    drawFixtureFrame(ctx, width, height, i / fps);
    await source.add(i / fps, 1 / fps);
  }
  await output.finalize();
  return new Blob([target.buffer!], { type: 'video/webm' });
}
