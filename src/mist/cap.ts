/**
 * Geometry of a sessile micro-droplet: a spherical cap of sphere radius R meeting the glass at the
 * contact angle θ. Seen from above (the only view the normal map needs) a cap with θ ≥ 90° shows
 * its full equator, radius R, which overhangs the wetted footprint R sin θ; a cap with θ < 90°
 * shows its footprint. The mist generator stores this *silhouette radius* r, so "two drops touch"
 * is the overlap of their discs in the plane, and every shape factor below is a ratio to r.
 */
export interface CapShape {
  /** Contact angle θ, radians (0 < θ < π). */
  contactAngle: number;
  /** R / r: sphere radius over silhouette radius (1 for θ ≥ 90°, 1 / sin θ below). */
  sphereRadiusFactor: number;
  /** Height of the sphere centre above the glass over r: −R cos θ / r (> 0 for θ > 90°). */
  centreHeightFactor: number;
  /** Apex height over r: R (1 − cos θ) / r. */
  apexHeightFactor: number;
  /** Volume over r³: (π/3)(R/r)³ (1 − cos θ)² (2 + cos θ). V ∝ r³ at a fixed contact angle. */
  volumeFactor: number;
  /** Silhouette radius over the diameter of the free spherical drop of the same volume. */
  radiusPerDiameter: number;
}

/** Shape factors of a spherical cap with contact angle `contactAngle` (radians). */
export function capShape(contactAngle: number): CapShape {
  if (!(contactAngle > 0 && contactAngle < Math.PI)) {
    throw new RangeError(`contact angle must lie in (0, π) rad, got ${contactAngle}`);
  }
  const cos = Math.cos(contactAngle);
  const sphereRadiusFactor = contactAngle >= Math.PI / 2 ? 1 : 1 / Math.sin(contactAngle);
  const volumeFactor = (Math.PI / 3) * sphereRadiusFactor ** 3 * (1 - cos) ** 2 * (2 + cos);
  return {
    contactAngle,
    sphereRadiusFactor,
    centreHeightFactor: -cos * sphereRadiusFactor,
    apexHeightFactor: sphereRadiusFactor * (1 - cos),
    volumeFactor,
    // equal volumes: (π/6) D³ = volumeFactor r³
    radiusPerDiameter: Math.cbrt(Math.PI / 6 / volumeFactor),
  };
}
