import { BufferGeometry, Float32BufferAttribute, Mesh, OrthographicCamera, type Material, type WebGLRenderer } from 'three';

/**
 * One triangle that covers the viewport, and the camera to draw it with: every full-screen pass
 * shares one instance (three.js `FullScreenQuad`). uv runs 0…1 over the viewport.
 */
export class FullScreenTriangle {
  readonly camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);
  private readonly geometry = new BufferGeometry();
  private readonly mesh: Mesh;

  constructor() {
    this.geometry.setAttribute('position', new Float32BufferAttribute([-1, 3, 0, -1, -1, 0, 3, -1, 0], 3));
    this.geometry.setAttribute('uv', new Float32BufferAttribute([0, 2, 0, 0, 2, 0], 2));
    this.mesh = new Mesh(this.geometry);
    this.mesh.frustumCulled = false;
  }

  /** Draws the triangle with `material` into the renderer's current target. */
  render(renderer: WebGLRenderer, material: Material): void {
    this.mesh.material = material;
    renderer.render(this.mesh, this.camera);
  }

  dispose(): void {
    this.geometry.dispose();
  }
}
