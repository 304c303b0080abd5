/**
 * The fields the integration samples per drop (hot-path H3: each a leaf `…For(posU, posV, i)` that
 * writes its `result`): the air over the glass, gusts, the contact-angle field and the wet film.
 * configure() runs when the parameters change, never in a step.
 */
import { DEG, kmh } from '../units';
import type { GlassShape } from '../formulas/glass';
import type { SimParams } from '../params';
import type { ContactAngles } from '../state/shape';
import { AirflowModel } from './airflow';
import { ContactField } from './contactField';
import { GustField } from './gusts';
import { WetnessField } from './wetness';

export class Fields {
  readonly airflow = new AirflowModel();
  readonly gusts = new GustField();
  readonly contact = new ContactField();
  readonly wetness = new WetnessField();

  configure(p: SimParams, g: GlassShape, angles: ContactAngles): void {
    if (p.contactAngleSpread > 0) this.contact.configure(p.seed, p.contactAngleSpread * DEG, p.contactCorrelationLength * 1e-3, angles.advancing, angles.receding);
    else this.contact.disable();
    const up = kmh(p.carSpeed) * p.airflowFactor;
    this.airflow.configure(p.airflowModel === 'windshield', up, kmh(p.crosswind), g.tilt, g.width, g.height, p.roofSpeedup, p.pillarSpill);
    this.gusts.configure(p.seed, p.turbulenceIntensity, p.turbulenceLength, kmh(p.crosswind), up, g.width, g.height);
    this.wetness.configure(p.wetTrails === 'on', g.width, g.height, p.wetDryingTime, p.wetRetention);
  }
}
