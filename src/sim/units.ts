/** Unit conversions used at the edges of the simulation (inside it everything is SI). */
export const DEG = Math.PI / 180;
/** µL (= mm³) → m³. */
export const microliters = (ul: number): number => ul * 1e-9;
/** m³ → µL. */
export const toMicroliters = (m3: number): number => m3 * 1e9;
/** km/h → m/s. */
export const kmh = (v: number): number => v / 3.6;
/** mm/h → m/s. */
export const mmPerHour = (r: number): number => r / 3.6e6;
