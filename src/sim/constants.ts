/** Physical constants at 20 °C and 1 atm (SI units), from docs/physics.md. */
export const SURFACE_TENSION = 0.0728; // γ, N/m
export const WATER_DENSITY = 998.2; // ρ_w, kg/m³
export const WATER_VISCOSITY = 1.002e-3; // μ_w, Pa·s
export const AIR_DENSITY = 1.204; // ρ_a, kg/m³
export const AIR_VISCOSITY = 1.81e-5; // μ_a, Pa·s
export const GRAVITY = 9.81; // g, m/s²
export const WATER_REFRACTIVE_INDEX = 1.333;
/** Capillary length √(γ / ρ_w g), m (≈ 2.73 mm): below it surface tension shapes the drop. */
export const CAPILLARY_LENGTH = Math.sqrt(SURFACE_TENSION / (WATER_DENSITY * GRAVITY));
/** Diffusivity of water vapour in air, m²/s (20 °C). */
export const VAPOUR_DIFFUSIVITY = 2.5e-5;
/** Density of saturated water vapour, kg/m³ (20 °C). */
export const SATURATED_VAPOUR_DENSITY = 0.0173;
