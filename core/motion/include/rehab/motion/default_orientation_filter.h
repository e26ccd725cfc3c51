// The default orientation filter of RehabMotion (estimator version 4 on): VQF, D. Laidig and
// T. Seel, "VQF: Highly accurate IMU orientation estimation with bias estimation and magnetic
// disturbance rejection", Information Fusion 91:187-204, 2023, as written from the paper in
// vqf_orientation_filter.h, with two changes, each for a stated reason:
//
// 1. tauMag = 18 s instead of the paper's 9 s, chosen by cross-validation: on the 20 BROAD
//    development trials, leaving one motion group out at a time and choosing among VQF's published
//    parameters with each of its two time constants halved, kept or doubled (9 sets) on the other
//    groups, every one of the nine folds chose tauMag doubled and tauAcc as published, in nine-axis
//    mode; in six-axis mode (where tauMag plays no part) every fold kept the published parameters.
//    So the choice does not depend on which group is held out. (`rehabmotion-cli eval-broad DIR
//    --filter vqf --cross-validate`; docs/validation.md, "Orientation fusion".)
// 2. `startInMotion`: a start built for a start while the limb moves, as when the pipeline starts a
//    node's filter again after a dropout (vqf_orientation_filter.h says what it does). The reason
//    is the soak's measurement of restarts in motion (docs/reliability.md), not BROAD, whose trials
//    all start at rest.
//
// Everything else is the paper's: its Kalman filter for the gyroscope bias at rest and in motion,
// rest detection, the magnetic disturbance test with its 60 s rejection timeout and new-field
// acceptance, and every other parameter at its published value.
#pragma once

#include "rehab/motion/vqf_orientation_filter.h"

namespace rehab::motion {

inline VqfParams defaultFilterParams(bool useMagnetometer) {
    VqfParams p;
    p.useMagnetometer = useMagnetometer;
    p.tauMagS = 18.0;
    p.startInMotion = true;
    return p;
}

} // namespace rehab::motion
