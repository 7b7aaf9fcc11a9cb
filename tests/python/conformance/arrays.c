/* arrays: FMI 3.0 arrays of fixed dimensions, as the Reference FMUs' StateSpace has them:
 * y = K·u (K a 2×3 matrix parameter, u a 3-vector input) and the state x' = y integrated
 * exactly over each step (u held), with every element addressed row-major.
 * Value references: 1 K (Float64 [2,3], fixed), 2 u (Float64 [3], input), 3 y (Float64 [2],
 * output), 4 x (Float64 [2], output, starts at 0). */
#include <stdio.h>

#include "model.h"

struct Model { double K[6], u[3], x[2]; };

const char *const MODEL_TOKEN = "{5b2f7d0e-conformance-arrays}";
size_t model_state_size(void) { return sizeof(Model); }

int model_reset(Instance *instance) {
    *instance->model = (Model){.K = {1, 2, 3, 4, 5, 6}, .u = {1, 0.5, 0.25}};
    return 0;
}
int model_exit_initialization(Instance *instance) { (void)instance; return 0; }

int model_count(unsigned vr) {
    switch (vr) { case 1: return 6; case 2: return 3; case 3: case 4: return 2; }
    return 0;
}

static double output(const Model *m, int i) {
    return m->K[3 * i] * m->u[0] + m->K[3 * i + 1] * m->u[1] + m->K[3 * i + 2] * m->u[2];
}

int model_get(Instance *instance, unsigned vr, int index, Value *value) {
    Model *m = instance->model;
    if (index < 0 || index >= model_count(vr)) {
        snprintf(instance->message, TEXT, "arrays: no element %d of %u", index, vr);
        return -1;
    }
    switch (vr) {
    case 1: value->real = m->K[index]; break;
    case 2: value->real = m->u[index]; break;
    case 3: value->real = output(m, index); break;
    case 4: value->real = m->x[index]; break;
    }
    return 0;
}

int model_set(Instance *instance, unsigned vr, int index, const Value *value) {
    Model *m = instance->model;
    if ((vr != 1 && vr != 2) || index < 0 || index >= model_count(vr)) {
        snprintf(instance->message, TEXT, "arrays: element %d of %u cannot be set", index, vr);
        return -1;
    }
    (vr == 1 ? m->K : m->u)[index] = value->real;
    return 0;
}

int model_step(Instance *instance, double h) {
    Model *m = instance->model;
    for (int i = 0; i < 2; i++) m->x[i] += h * output(m, i);
    instance->time += h;
    return 0;
}
