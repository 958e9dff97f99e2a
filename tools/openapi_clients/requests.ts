// check.sh type-checks this file with `tsc --noEmit --strict` against the types that
// openapi-typescript generates from openapi.yaml (./schema.d.ts, written next to a copy of this
// file). Every `export const` must type-check, except the ones under `@ts-expect-error`, which
// must not (tsc reports an unused directive otherwise), so the check can fail both ways.
import type { components, paths } from "./schema";

type PredictionRequest = components["schemas"]["PredictionRequest"];
/** The JSON request body of POST /v1/predictions, as a generated client sees it. */
type PostPredictionsBody = NonNullable<paths["/v1/predictions"]["post"]["requestBody"]>["content"]["application/json"];

// The body of POST /v1/predictions is the PredictionRequest schema, both ways round.
export const bodyIsSchema = (b: PostPredictionsBody): PredictionRequest => b;
export const schemaIsBody = (r: PredictionRequest): PostPredictionsBody => r;

// README.md's curl example, copied (check.sh also checks the README's own text when it finds it).
export const readme: PostPredictionsBody = {
  "subject":{"mass_kg":74.4,"stature_cm":178.4,"hip_to_hip_cm":16.7,"femur_cm":42.8,"leg_cm":41.2},
  "strength":{"groups":{"knee_flexors":0.6225,"knee_extensors":0.561,"hip_abductors":0.554,"hip_adductors":0.593}},
  "task":"one_foot_braking",
  "posture":{"convention":"seed","hip_flexion":121.5,"hip_abduction":94.6,"knee":144.3,"ankle":88.7},
  "pedal":{"force_x_N":603.1,"force_y_N":347.6,"torque_z_Nm":33.6},
  "criterion":"minmax"};

// A generic load case: the model's posture for the right leg, no loads, no gravity.
export const loadCase: PostPredictionsBody = {"posture":{"convention":"model","right":{"hip_flexion":0,"hip_adduction":0,"hip_rotation":0,"knee_angle":0,"ankle_angle":0,"subtalar_angle":0}},"loads":[],"gravity":false};

// Must NOT type-check: the README's request with a task the API does not have (kept on one line,
// so that the directive covers wherever tsc reports the error).
// @ts-expect-error "one_foot_pushing" is not a task
export const unknownTask: PostPredictionsBody = {"subject":{"mass_kg":74.4,"stature_cm":178.4,"hip_to_hip_cm":16.7,"femur_cm":42.8,"leg_cm":41.2},"strength":{"groups":{"knee_flexors":0.6225,"knee_extensors":0.561,"hip_abductors":0.554,"hip_adductors":0.593}},"task":"one_foot_pushing","posture":{"convention":"seed","hip_flexion":121.5,"hip_abduction":94.6,"knee":144.3,"ankle":88.7},"pedal":{"force_x_N":603.1,"force_y_N":347.6,"torque_z_Nm":33.6},"criterion":"minmax"};

// Must NOT type-check: the generic load case with a posture convention that does not exist.
// @ts-expect-error "opensim" is not a posture convention
export const unknownConvention: PostPredictionsBody = {"posture":{"convention":"opensim","right":{"hip_flexion":0,"hip_adduction":0,"hip_rotation":0,"knee_angle":0,"ankle_angle":0,"subtalar_angle":0}},"loads":[],"gravity":false};
