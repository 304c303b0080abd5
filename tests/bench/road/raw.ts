// Raw WebGL2 costs in this browser, each to completion (1-pixel readPixels), at the road target's
// size: MSAA resolve (blitFramebuffer) and generateMipmap for RGBA8 and SRGB8_ALPHA8, and a
// full-screen copy pass into each format.
function program(gl: WebGL2RenderingContext, fragment: string): WebGLProgram {
  const vs = gl.createShader(gl.VERTEX_SHADER)!;
  gl.shaderSource(vs, `#version 300 es
out vec2 vUv;
void main() { vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2); vUv = p; gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }`);
  gl.compileShader(vs);
  const fs = gl.createShader(gl.FRAGMENT_SHADER)!;
  gl.shaderSource(fs, `#version 300 es
precision highp float;
in vec2 vUv;
uniform sampler2D uSource;
uniform float uLod;
out vec4 colour;
${fragment}`);
  gl.compileShader(fs);
  if (!gl.getShaderParameter(fs, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(fs) ?? 'compile');
  const p = gl.createProgram()!;
  gl.attachShader(p, vs);
  gl.attachShader(p, fs);
  gl.linkProgram(p);
  return p;
}

export function rawCosts(gl: WebGL2RenderingContext, width: number, height: number): Record<string, number> {
  const pixel = new Uint8Array(4);
  const results: Record<string, number> = {};
  const time = (name: string, body: () => void, readFb: WebGLFramebuffer, repeats = 7): void => {
    const times: number[] = [];
    for (let i = 0; i < repeats + 2; i++) {
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, readFb);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      const t0 = performance.now();
      body();
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, readFb);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      if (i > 1) times.push(performance.now() - t0);
    }
    times.sort((a, b) => a - b);
    results[name] = +times[0].toFixed(1);
    results[`${name} (median)`] = +times[Math.floor(times.length / 2)].toFixed(1);
  };
  gl.disable(gl.DEPTH_TEST);
  gl.disable(gl.BLEND);
  const vao = gl.createVertexArray();
  gl.bindVertexArray(vao);
  const pattern = program(gl, 'void main() { colour = vec4(fract(gl_FragCoord.xy * vec2(0.37, 0.11)), 0.5, 1.0); }');
  const copy = program(gl, 'void main() { colour = textureLod(uSource, vUv, uLod); }');
  const draw = (p: WebGLProgram, w: number, h: number): void => {
    gl.useProgram(p);
    gl.viewport(0, 0, w, h);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  };
  const levels = Math.floor(Math.log2(Math.max(width, height))) + 1;
  const textures: Record<string, WebGLTexture> = {};
  const fbs: Record<string, WebGLFramebuffer[]> = {};
  for (const [label, format] of [['rgba8', gl.RGBA8], ['srgb8', gl.SRGB8_ALPHA8]] as const) {
    const texture = gl.createTexture()!;
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texStorage2D(gl.TEXTURE_2D, levels, format, width, height);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
    textures[label] = texture;
    fbs[label] = [];
    for (let level = 0; level < levels; level++) {
      const fb = gl.createFramebuffer()!;
      gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, level);
      fbs[label].push(fb);
    }
    const resolveFb = fbs[label][0];
    time(`${label} pattern pass (no MSAA)`, () => {
      gl.bindFramebuffer(gl.FRAMEBUFFER, resolveFb);
      draw(pattern, width, height);
    }, resolveFb);
    time(`${label} generateMipmap`, () => {
      gl.bindTexture(gl.TEXTURE_2D, texture);
      gl.generateMipmap(gl.TEXTURE_2D);
    }, resolveFb);
    time(`${label} mipmaps by shader (bilinear from the level above)`, () => {
      gl.bindTexture(gl.TEXTURE_2D, texture);
      const lod = gl.getUniformLocation(copy, 'uLod');
      gl.useProgram(copy);
      for (let level = 1; level < levels; level++) {
        gl.uniform1f(lod, level - 1);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_BASE_LEVEL, level - 1);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAX_LEVEL, level - 1);
        gl.bindFramebuffer(gl.FRAMEBUFFER, fbs[label][level]);
        draw(copy, Math.max(1, width >> level), Math.max(1, height >> level));
      }
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_BASE_LEVEL, 0);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAX_LEVEL, 1000);
    }, resolveFb);
    for (const samples of [4]) {
      const msFb = gl.createFramebuffer()!;
      gl.bindFramebuffer(gl.FRAMEBUFFER, msFb);
      const colour = gl.createRenderbuffer()!;
      gl.bindRenderbuffer(gl.RENDERBUFFER, colour);
      gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, format, width, height);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, colour);
      const msDepth = gl.createRenderbuffer()!;
      gl.bindRenderbuffer(gl.RENDERBUFFER, msDepth);
      gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, gl.DEPTH_COMPONENT24, width, height);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, msDepth);
      const fill = (): void => {
        gl.bindFramebuffer(gl.FRAMEBUFFER, msFb);
        gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
        draw(pattern, width, height);
      };
      const blit = (): void => {
        gl.bindFramebuffer(gl.READ_FRAMEBUFFER, msFb);
        gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, resolveFb);
        gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
      };
      time(`${label} x${samples} clear+pattern`, () => { fill(); gl.bindFramebuffer(gl.FRAMEBUFFER, resolveFb); gl.clear(gl.COLOR_BUFFER_BIT); }, resolveFb);
      time(`${label} x${samples} clear+pattern+resolve`, () => { fill(); blit(); }, resolveFb);
      gl.deleteFramebuffer(msFb);
      gl.deleteRenderbuffer(colour);
      gl.deleteRenderbuffer(msDepth);
    }
  }
  // linear RGBA8 → sRGB copy pass
  gl.bindTexture(gl.TEXTURE_2D, textures.rgba8);
  gl.useProgram(copy);
  gl.uniform1f(gl.getUniformLocation(copy, 'uLod'), 0);
  time('copy rgba8 → srgb8 (full screen)', () => {
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbs.srgb8[0]);
    draw(copy, width, height);
  }, fbs.srgb8[0]);
  gl.bindTexture(gl.TEXTURE_2D, textures.srgb8);
  time('copy srgb8 → rgba8 (full screen)', () => {
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbs.rgba8[0]);
    draw(copy, width, height);
  }, fbs.rgba8[0]);
  return results;
}
